// Copyright 2026 grasp3 maintainers
//
// Redistribution and use in source and binary forms, with or without
// modification, are permitted provided that the following conditions are met:
//
//    * Redistributions of source code must retain the above copyright
//      notice, this list of conditions and the following disclaimer.
//
//    * Redistributions in binary form must reproduce the above copyright
//      notice, this list of conditions and the following disclaimer in the
//      documentation and/or other materials provided with the distribution.
//
//    * Neither the name of the grasp3 maintainers nor the names of its
//      contributors may be used to endorse or promote products derived from
//      this software without specific prior written permission.
//
// THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
// AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
// IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
// ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE
// LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR
// CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF
// SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS
// INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN
// CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE)
// ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
// POSSIBILITY OF SUCH DAMAGE.

// The clearance query of grippers._index.near_clearance, segment by segment: the same cells,
// the same edges, the same floating-point operations, so the same values and witnesses.
#include "clearance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace grasp3
{

namespace
{

double clip01(double x) {return std::min(std::max(x, 0.0), 1.0);}

// numpy's maximum and minimum: a NaN wins
double np_max(double a, double b) {return (std::isnan(a) || std::isnan(b)) ? NAN : std::max(a, b);}
double np_min(double a, double b) {return (std::isnan(a) || std::isnan(b)) ? NAN : std::min(a, b);}

// numpy's floor(x).astype(intp) then clip(0, top - 1): an out-of-range or NaN cast gives
// INT64_MIN on numpy's platforms, which the clip makes 0.
int64_t cell_index(double x, int64_t top)
{
  const double f = std::floor(x);
  if (!(f > -9.2e18 && f < 9.2e18)) {
    return 0;
  }
  const int64_t i = static_cast<int64_t>(f);
  return std::min(std::max<int64_t>(i, 0), top - 1);
}

double foot2(double px, double py, double ux, double uy, double uu)
{
  const double t = clip01((px * ux + py * uy) / uu);
  const double ex = px - t * ux, ey = py - t * uy;
  return ex * ex + ey * ey;
}

// Every cell the segment grown by the square [-r, r]^2 meets (EdgeGrid._cells), each once.
template<typename Visit>
void visit_cells(const EdgeGridView & g, double s0x, double s0y, double s1x, double s1y,
  double rr, Visit visit)
{
  const bool xmajor = std::fabs(s1x - s0x) >= std::fabs(s1y - s0y);
  const double a0 = xmajor ? s0x - g.ox : s0y - g.oy, a1 = xmajor ? s1x - g.ox : s1y - g.oy;
  const double b0 = xmajor ? s0y - g.oy : s0x - g.ox, b1 = xmajor ? s1y - g.oy : s1x - g.ox;
  const int64_t nu = xmajor ? g.nx : g.ny, nv = xmajor ? g.ny : g.nx;
  const int64_t lo_u = cell_index((std::min(a0, a1) - rr) / g.cell, nu);
  const int64_t hi_u = cell_index((std::max(a0, a1) + rr) / g.cell, nu);
  const double du = a1 - a0;
  const double safe = du != 0 ? du : 1.0;
  for (int64_t col = lo_u; col <= hi_u; ++col) {
    const double ta = (static_cast<double>(col) * g.cell - rr - a0) / safe;
    const double tb = (static_cast<double>(col + 1) * g.cell + rr - a0) / safe;
    double t0 = clip01(std::min(ta, tb)), t1 = clip01(std::max(ta, tb));
    if (du == 0) {
      t0 = 0.0;
      t1 = 1.0;
    }
    const double va = b0 + t0 * (b1 - b0), vb = b0 + t1 * (b1 - b0);
    const int64_t lo_v = cell_index((std::min(va, vb) - rr) / g.cell, nv);
    const int64_t hi_v = cell_index((std::max(va, vb) + rr) / g.cell, nv);
    for (int64_t w = lo_v; w <= hi_v; ++w) {
      visit(xmajor ? col * g.ny + w : w * g.ny + col);
    }
  }
}

}  // namespace

double segment_separation(double ax, double ay, double bx, double by, double cx, double cy,
  double dx, double dy, double tiny)
{
  const double ux = bx - ax, uy = by - ay, vx = dx - cx, vy = dy - cy;
  const double uu = np_max(ux * ux + uy * uy, tiny), vv = np_max(vx * vx + vy * vy, tiny);
  const double d2 = np_min(
    np_min(foot2(ax - cx, ay - cy, vx, vy, vv), foot2(bx - cx, by - cy, vx, vy, vv)),
    np_min(foot2(cx - ax, cy - ay, ux, uy, uu), foot2(dx - ax, dy - ay, ux, uy, uu)));
  const double ox = ax - cx, oy = ay - cy;
  const double det = -(ux * vy - uy * vx);
  const bool ok = std::fabs(det) > tiny;
  const double safe = ok ? det : 1.0;
  const double alpha = (-vx * oy + vy * ox) / safe;
  const double beta = (ox * uy - oy * ux) / safe;
  if (ok && alpha > 0 && alpha < 1 && beta > 0 && beta < 1) {
    const double depth = np_min(np_min(alpha, 1 - alpha) * std::fabs(det) / std::sqrt(vv),
        np_min(beta, 1 - beta) * std::fabs(det) / std::sqrt(uu));
    return -depth;
  }
  return std::sqrt(d2);
}

void near_clearance(const EdgeGridView & g, const double * S0, const double * S1,
  const double * cap, int64_t B, const int64_t * skip, int64_t nskip, bool want_crossings,
  ClearanceOut & out)
{
  out.sep.assign(cap, cap + B);
  out.witness.assign(B, -1);
  out.work = 0;
  out.cross_q.clear();
  out.cross_e.clear();
  std::vector<int64_t> seen(g.n, -1), crossing;
  for (int64_t k = 0; k < B; ++k) {
    const double s0x = S0[2 * k], s0y = S0[2 * k + 1], s1x = S1[2 * k], s1y = S1[2 * k + 1];
    const double c = cap[k];
    const double rr = std::max(c, 0.0) + g.pad;   // EdgeGrid.near's radius
    const double lox = std::min(s0x, s1x), hix = std::max(s0x, s1x);
    const double loy = std::min(s0y, s1y), hiy = std::max(s0y, s1y);
    double m = c;
    int64_t wit = -1;
    crossing.clear();
    visit_cells(g, s0x, s0y, s1x, s1y, rr, [&](int64_t cell) {
        for (int64_t x = g.start[cell]; x < g.start[cell + 1]; ++x) {
          const int64_t e = g.edges[x];
          if (seen[e] == k) {
            continue;
          }
          seen[e] = k;
          bool skipped = false;
          for (int64_t j = 0; j < nskip; ++j) {
            skipped = skipped || skip[j * B + k] == e;
          }
          if (skipped) {
            continue;
          }
          ++out.work;
          const double gx = std::max(std::max(lox - g.hi[2 * e], g.lo[2 * e] - hix), 0.0);
          const double gy = std::max(std::max(loy - g.hi[2 * e + 1], g.lo[2 * e + 1] - hiy),
              0.0);
          if (!(gx * gx + gy * gy < c * c)) {
            continue;
          }
          const double s = segment_separation(s0x, s0y, s1x, s1y, g.P[2 * e], g.P[2 * e + 1],
              g.Q[2 * e], g.Q[2 * e + 1], g.tiny);
          if (want_crossings && s <= 0) {
            crossing.push_back(e);
          }
          if (s < m || (s == m && e > wit)) {
            m = s;
            wit = e;
          }
        }
      });
    out.sep[k] = m;
    out.witness[k] = wit;
    if (!crossing.empty()) {
      std::sort(crossing.begin(), crossing.end());
      for (const int64_t e : crossing) {
        out.cross_q.push_back(k);
        out.cross_e.push_back(e);
      }
    }
  }
}

void all_edges(const EdgeGridView & g, const double * S0, const double * S1,
  const double * cap, int64_t B, const int64_t * skip, int64_t nskip, bool want_crossings,
  ClearanceOut & out)
{
  out.sep.assign(cap, cap + B);
  out.witness.assign(B, -1);
  out.work = B * g.n;
  const double inf = std::numeric_limits<double>::infinity();
  for (int64_t k = 0; k < B; ++k) {
    int64_t best = -1;
    double low = inf;
    bool nan = false;
    for (int64_t e = 0; e < g.n; ++e) {
      bool skipped = false;
      for (int64_t j = 0; j < nskip; ++j) {
        skipped = skipped || skip[j * B + k] == e;
      }
      const double s = skipped ? inf : segment_separation(S0[2 * k], S0[2 * k + 1],
        S1[2 * k], S1[2 * k + 1], g.P[2 * e], g.P[2 * e + 1], g.Q[2 * e], g.Q[2 * e + 1],
        g.tiny);
      if (want_crossings && s <= 0) {
        out.cross_q.push_back(k);
        out.cross_e.push_back(e);
      }
      if (best < 0 || (!nan && (std::isnan(s) || s < low))) {
        best = e;
        low = s;
        nan = std::isnan(s);
      }
    }
    if (best >= 0 && low < out.sep[k]) {
      out.sep[k] = low;
      out.witness[k] = best;
    }
  }
}

void region_clear(const EdgeGridView & g, const double * V, int64_t B, int64_t m,
  const double * orient, const double * S0, const double * S1, const double * reach,
  const int64_t * skip, int64_t nskip, double R, bool strict, bool direct, uint8_t * clear)
{
  std::vector<int64_t> seen(g.n, -1);
  for (int64_t b = 0; b < B; ++b) {
    const double * W = V + 2 * m * b;
    bool ok = true;
    auto test = [&](int64_t e) {
        if (!ok || seen[e] == b) {
          return;
        }
        seen[e] = b;
        for (int64_t j = 0; j < nskip; ++j) {
          if (skip[j * B + b] == e) {
            return;
          }
        }
        const double e0x = g.P[2 * e], e0y = g.P[2 * e + 1];
        const double e1x = g.Q[2 * e], e1y = g.Q[2 * e + 1];
        double sep = INFINITY;
        bool inside = true;
        for (int64_t k = 0; k < m; ++k) {
          const int64_t l = (k + 1) % m;
          const double ax = W[2 * k], ay = W[2 * k + 1], cx = W[2 * l], cy = W[2 * l + 1];
          const double s = segment_separation(ax, ay, cx, cy, e0x, e0y, e1x, e1y, g.tiny);
          sep = np_min(sep, s);
          inside = inside && orient[b] * ((cx - ax) * (e0y - ay) - (cy - ay) * (e0x - ax)) > 0;
        }
        if (inside || (strict ? sep <= R : sep < R)) {
          ok = false;
        }
      };
    if (direct) {
      for (int64_t e = 0; e < g.n; ++e) {
        test(e);
      }
    } else {
      visit_cells(g, S0[2 * b], S0[2 * b + 1], S1[2 * b], S1[2 * b + 1], reach[b] + g.pad,
        [&](int64_t cell) {
          for (int64_t x = g.start[cell]; x < g.start[cell + 1]; ++x) {
            test(g.edges[x]);
          }
        });
    }
    clear[b] = ok;
  }
}

static bool corner_blocked(const double * vv, const double * ba, const double * q, double e0x,
  double e0y, double e1x, double e1y, double opmax, int kind, double open_hi)
{
  const double turn = kind == 1 ? -1.0 : 1.0;
  const double tx = e1x - e0x, ty = e1y - e0y;
  // E0 and E1 strictly on opposite sides of every corner grasp's line
  bool p0 = true, n0 = true, p1 = true, n1 = true;
  for (int c = 0; c < 4; ++c) {
    const int a = kind == 2 ? c % 2 : c / 2;
    const double ax = ba[2 * a], ay = ba[2 * a + 1], ux = vv[2 * c], uy = vv[2 * c + 1];
    const double f0 = ux * (e0y - ay) - uy * (e0x - ax);
    const double f1 = ux * (e1y - ay) - uy * (e1x - ax);
    p0 = p0 && f0 > 0;
    n0 = n0 && f0 < 0;
    p1 = p1 && f1 > 0;
    n1 = n1 && f1 < 0;
  }
  const bool apart = (p0 && n1) || (n0 && p1);
  double gc[2];
  for (int a = 0; a < 2; ++a) {
    gc[a] = tx * (ba[2 * a + 1] - e0y) - ty * (ba[2 * a] - e0x);
  }
  const double sigma = (gc[0] > 0 && gc[1] > 0) ? 1.0 :
    ((gc[0] < 0 && gc[1] < 0) ? -1.0 : 0.0);
  if (kind == 0) {
    bool other = true;
    for (int a = 0; a < 2; ++a) {
      const double g2 = tx * (q[2 * a + 1] - e0y) - ty * (q[2 * a] - e0x);
      other = other && sigma * g2 < 0;
    }
    return apart && sigma != 0 && other;
  }
  // the far end base + turn * travel * d lies strictly beyond the edge's line
  const double G = np_max(sigma * gc[0], sigma * gc[1]);
  double cmin = INFINITY;
  for (int c = 0; c < 4; ++c) {
    const double x = (-turn * sigma) * (tx * vv[2 * c + 1] - ty * vv[2 * c]);
    cmin = np_min(cmin, x);
  }
  const double tmin = 0.5 * std::max(open_hi - opmax, 0.0);
  return apart && sigma != 0 && cmin > 0 && tmin * cmin > G * opmax;
}

void corners_blocked(const double * v, const double * base, const double * q2,
  const double * E0, const double * E1, const double * opmax, int64_t m, int kind,
  double open_hi, uint8_t * blocked)
{
  for (int64_t b = 0; b < m; ++b) {
    blocked[b] = corner_blocked(v + 8 * b, base + 4 * b, q2 + 4 * b, E0[2 * b], E0[2 * b + 1],
      E1[2 * b], E1[2 * b + 1], opmax[b], kind, open_hi);
  }
}

static bool chain_blocked(const double * C, const double * vv, const double * an,
  const double * factors, int64_t steps, double half_open)
{
  double mx[4], my[4];
  for (int c = 0; c < 4; ++c) {   // mid = 0.5 * (anchor + anchor + v)
    mx[c] = 0.5 * (an[2 * c] + an[2 * c] + vv[2 * c]);
    my[c] = 0.5 * (an[2 * c + 1] + an[2 * c + 1] + vv[2 * c + 1]);
  }
  for (int64_t k = 0; k <= steps; ++k) {
    const double f = factors[k];
    const double wx[3] = {C[2] + f * (C[0] - C[2]), C[2], C[2] + f * (C[4] - C[2])};
    const double wy[3] = {C[3] + f * (C[1] - C[3]), C[3], C[3] + f * (C[5] - C[3])};
    bool pos0 = true, neg0 = true, pos2 = true, neg2 = true;
    for (int c = 0; c < 4; ++c) {
      const double ax = an[2 * c], ay = an[2 * c + 1], ux = vv[2 * c], uy = vv[2 * c + 1];
      const double f0 = ux * (wy[0] - ay) - uy * (wx[0] - ax);
      const double f2 = ux * (wy[2] - ay) - uy * (wx[2] - ax);
      pos0 = pos0 && f0 > 0;
      neg0 = neg0 && f0 < 0;
      pos2 = pos2 && f2 > 0;
      neg2 = neg2 && f2 < 0;
    }
    if (!((pos0 && neg2) || (neg0 && pos2))) {
      continue;
    }
    double far = 0.0;
    bool nan = false;
    for (int w = 0; w < 3; ++w) {
      for (int c = 0; c < 4; ++c) {
        const double d = std::hypot(wx[w] - mx[c], wy[w] - my[c]);
        nan = nan || std::isnan(d);
        far = std::max(far, d);
      }
    }
    if (!nan && far <= half_open) {
      return true;
    }
  }
  return false;
}

void chain_blocks(const double * V, const double * v, const double * anchor,
  const uint8_t * ok, int64_t m, const double * factors, int64_t steps, double half_open,
  uint8_t * blocked)
{
  for (int64_t b = 0; b < m; ++b) {
    blocked[b] = ok[b] && chain_blocked(V + 6 * b, v + 8 * b, anchor + 8 * b, factors, steps,
      half_open);
  }
}

// parallel_jaw._sweep_start_blocked for one box: the sweep's first part against edge e
static bool sweep_start_blocked(const EdgeGridView & g, int64_t e, const double * c,
  const double * f, double lip_c, double turn, double slack, double R, bool strict)
{
  const double Dx = f[0] - c[0], Dy = f[1] - c[1];
  const double length = std::hypot(Dx, Dy);
  const double safe = length > 0 ? length : 1.0;
  const double ux = Dx / safe, uy = Dy / safe;
  const double ax = g.P[2 * e], ay = g.P[2 * e + 1], bx = g.Q[2 * e], by = g.Q[2 * e + 1];
  const double far = np_max((ax - c[0]) * ux + (ay - c[1]) * uy,
      (bx - c[0]) * ux + (by - c[1]) * uy);
  const double L = np_min(2.0 * np_max(far, 0.0), length - slack);
  const double sep = segment_separation(c[0], c[1], c[0] + L * ux, c[1] + L * uy, ax, ay,
      bx, by, g.tiny) - R;
  const double lip = lip_c + L * turn;
  return length > 0 && L > 0 && (strict ? sep + lip <= 0 : sep + lip < 0);
}

void clearance_stage(const EdgeGridView & g, bool direct, const double * S0,
  const double * S1, const double * cap, int64_t m, const int64_t * skip, int64_t nskip,
  const StageRule & rule, const StageBoxes & boxes, StageOut & out)
{
  ClearanceOut q;
  if (direct) {
    all_edges(g, S0, S1, cap, m, skip, nskip, true, q);
  } else {
    near_clearance(g, S0, S1, cap, m, skip, nskip, true, q);
  }
  out.sep = q.sep;
  out.margin.resize(m);
  out.excluded.assign(m, 0);
  out.work = q.work;
  size_t x = 0;   // the crossings, by segment
  for (int64_t k = 0; k < m; ++k) {
    const int64_t b = rule.t[k];
    const double sep = q.sep[k];
    const int64_t wit = q.witness[k];
    const double mm = np_min(rule.m_prev[k], sep - rule.R);
    out.margin[k] = mm;
    const double * vv = boxes.v + 8 * b;
    const double * ba = boxes.base + 4 * b;
    const double * q2 = boxes.q2 + 4 * b;
    auto blocked_by = [&](int64_t e) {
        return corner_blocked(vv, ba, q2, g.P[2 * e], g.P[2 * e + 1], g.Q[2 * e],
          g.Q[2 * e + 1], boxes.opmax[b], rule.kind, boxes.open_hi);
      };
    bool ex = rule.strict ? mm + rule.lip[k] <= 0 : mm + rule.lip[k] < 0;
    if (!ex && sep < 0 && wit >= 0) {
      ex = blocked_by(wit);
    }
    if (rule.point_tips && !ex && sep <= boxes.point_tip_clear && wit >= 0) {
      double an[8];
      for (int c = 0; c < 4; ++c) {   // the first contacts, repeated (corner 2a + b: q1[a])
        an[2 * c] = boxes.q1[4 * b + 2 * (c / 2)];
        an[2 * c + 1] = boxes.q1[4 * b + 2 * (c / 2) + 1];
      }
      for (int64_t off = -1; off <= 0 && !ex; ++off) {
        const int64_t first = ((wit + off) % g.n + g.n) % g.n;
        const int64_t next = (first + 1) % g.n;
        const bool ok = first != boxes.E1[b] && first != boxes.E2[b] &&
          next != boxes.E1[b] && next != boxes.E2[b];
        if (ok) {
          double C[6];
          for (int64_t j = 0; j < 3; ++j) {
            const int64_t e = (first + j) % g.n;
            C[2 * j] = g.P[2 * e];
            C[2 * j + 1] = g.P[2 * e + 1];
          }
          ex = chain_blocked(C, vv, an, boxes.factors, boxes.steps, boxes.half_open);
        }
      }
    }
    if (rule.kind != 0 && !ex && wit >= 0) {
      ex = sweep_start_blocked(g, wit, rule.a0 + 2 * b, rule.a1 + 2 * b, rule.lip_c[b],
        rule.turn[b], rule.slack[b], rule.R, rule.strict);
    }
    for (; x < q.cross_q.size() && q.cross_q[x] == k; ++x) {
      ex = ex || blocked_by(q.cross_e[x]);
    }
    out.excluded[k] = ex;
  }
}

}  // namespace grasp3
