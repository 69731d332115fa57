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

// The gripper searches' epsilon bounds and hull qualities (grippers._bounds,
// geometry.wrenches.hull_quality_many), box by box: the same floating-point operations in the
// same order as the numpy references (einsum and small reductions sum in index order; x ** 2
// is x * x; cubes are written (x * x) * x in both), so the same values.
#include "bounds.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace grasp3
{

namespace
{

constexpr int kMaxPoints = 7;
constexpr int kMaxTriples = 35;     // C(7, 3)
constexpr int kMaxD = 2;
constexpr double kInf = std::numeric_limits<double>::infinity();

// numpy's maximum and minimum: the first argument on ties, a NaN wins
double np_max(double a, double b) {return (a >= b || std::isnan(a)) ? a : b;}
double np_min(double a, double b) {return (a <= b || std::isnan(a)) ? a : b;}

// numpy.cross of two 3-vectors
void cross3(const double * a, const double * b, double * out)
{
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

double dot3(const double * a, const double * b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The C(m, 3) triples in lexicographic order; returns their count.
int triples(int m, int (*tri)[3])
{
  int P = 0;
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      for (int k = j + 1; k < m; ++k) {
        tri[P][0] = i;
        tri[P][1] = j;
        tri[P][2] = k;
        ++P;
      }
    }
  }
  return P;
}

// The largest distance of a point from the points' mean (W.mean(axis=1), then the norms).
double spread_of(const double * w, int m)
{
  double mean[3];
  for (int k = 0; k < 3; ++k) {
    double s = w[k];
    for (int i = 1; i < m; ++i) {
      s += w[3 * i + k];
    }
    mean[k] = s / m;
  }
  double out = -kInf;
  for (int i = 0; i < m; ++i) {
    const double x = w[3 * i] - mean[0], y = w[3 * i + 1] - mean[1], z = w[3 * i + 2] - mean[2];
    out = np_max(out, std::sqrt(x * x + y * y + z * z));
  }
  return out;
}

// hull_facets_many for one point set w (m, 3).
void facets_of(const double * w, int m, const int (*tri)[3], int P, const HullTolerances & t,
  double * Z, double * off, uint8_t * facet)
{
  const double spread = spread_of(w, m);
  const double floor = np_max(spread, t.tiny);
  const double lim = t.hull_tol * (floor * floor);
  const double tol = t.hull_tol * spread;
  for (int p = 0; p < P; ++p) {
    const double * a = w + 3 * tri[p][0];
    const double * b = w + 3 * tri[p][1];
    const double * c = w + 3 * tri[p][2];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double N[3];
    cross3(e1, e2, N);
    const double length = std::sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
    const bool ok = length > lim;
    const double div = ok ? length : 1.0;
    N[0] /= div;
    N[1] /= div;
    N[2] /= div;
    const double o = dot3(N, a);
    bool below = ok, above = ok;
    for (int i = 0; i < m; ++i) {
      const double s = dot3(w + 3 * i, N) - o;
      below = below && s <= tol;
      above = above && s >= -tol;
    }
    const bool flip = (above && !below) || (above && below && o > 0);
    const double sign = flip ? -1.0 : 1.0;
    Z[3 * p] = N[0] * sign;
    Z[3 * p + 1] = N[1] * sign;
    Z[3 * p + 2] = N[2] * sign;
    off[p] = o * sign;
    facet[p] = below || above;
  }
}

// The faces (a, b, c) of a tetrahedron and the vertex o opposite each.
constexpr int kTetra[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};

// wrenches._tetrahedron_quality of one tetrahedron w (4, 3).
double tetrahedron_quality(const double * w, const HullTolerances & t)
{
  const double floor = np_max(spread_of(w, 4), t.tiny);
  const double flat_tol = t.hull_tol * ((floor * floor) * floor);
  double out = kInf;
  bool flat = false;
  for (const auto & f : kTetra) {
    const double * a = w + 3 * f[0];
    const double * b = w + 3 * f[1];
    const double * c = w + 3 * f[2];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double N[3];
    cross3(e1, e2, N);
    const double length = std::sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
    const double o = dot3(N, a);
    const double side = dot3(N, w + 3 * f[3]) - o;
    flat = flat || std::fabs(side) <= flat_tol;
    out = np_min(out, (side < 0 ? o : -o) / np_max(length, t.tiny));
  }
  return flat ? 0.0 : out;
}

// _bounds.direction_bound of one box.
double direction_bound(const double * w, const double * A, const double * H, int m, int d,
  const double * Z, const uint8_t * facet, int P)
{
  double slack[kMaxPoints];
  for (int i = 0; i < m; ++i) {
    double s = std::fabs(A[d * i]) * H[0];
    for (int k = 1; k < d; ++k) {
      s += std::fabs(A[d * i + k]) * H[k];
    }
    slack[i] = s;
  }
  double out = kInf;
  for (int p = 0; p < P; ++p) {
    if (!facet[p]) {
      continue;
    }
    const double * z = Z + 3 * p;
    double top = -kInf;
    for (int i = 0; i < m; ++i) {
      top = np_max(top, dot3(z, w + 3 * i) + std::fabs(z[2]) * slack[i]);
    }
    out = np_min(out, top);
  }
  return out;
}

// One face plane through wrenches a, b, c: N = N0 + G d (_bounds._planes), G's last row 0.
struct Plane
{
  double N0[3];
  double G[3][kMaxD];
};

Plane plane_of(const double * w, const double * A, int d, int a, int b, int c)
{
  Plane out{};
  double p[3], q[3];
  for (int k = 0; k < 3; ++k) {
    p[k] = w[3 * b + k] - w[3 * a + k];
    q[k] = w[3 * c + k] - w[3 * a + k];
  }
  cross3(p, q, out.N0);
  for (int k = 0; k < d; ++k) {
    const double dp = A[d * b + k] - A[d * a + k], dq = A[d * c + k] - A[d * a + k];
    out.G[0][k] = p[1] * dq - dp * q[1];
    out.G[1][k] = dp * q[0] - p[0] * dq;
    out.G[2][k] = 0.0;
  }
  return out;
}

// sum_k G[k][j] v[k] (einsum 'bpkd,bpk->bpd'): over the three rows, in order.
double g_dot(const Plane & f, int j, const double * v)
{
  return f.G[0][j] * v[0] + f.G[1][j] * v[1] + f.G[2][j] * v[2];
}

// _bounds._lp_min of one box's four faces: values f, gradients g (4, d), Hessian bounds M.
double lp_min(const double * f, const double (*g)[kMaxD], const double * M, const double * H,
  int d, double tiny)
{
  constexpr int kPairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  constexpr int kTri[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  double lam[4 + 6 * kMaxD + 4][4] = {};
  bool ok[4 + 6 * kMaxD + 4];
  int C = 0;
  for (int p = 0; p < 4; ++p, ++C) {
    lam[C][p] = 1.0;
    ok[C] = true;
  }
  for (int k = 0; k < d; ++k) {
    for (const auto & pr : kPairs) {
      const double gi = g[pr[0]][k], gj = g[pr[1]][k];
      const double den = gi - gj;
      const bool nz = den != 0;
      const double t = nz ? -gj / den : 0.0;
      ok[C] = nz && t >= 0 && t <= 1;
      lam[C][pr[0]] = t;
      lam[C][pr[1]] = 1.0 - t;
      ++C;
    }
  }
  if (d == 2) {
    for (const auto & tr : kTri) {
      const double x[3] = {g[tr[0]][0], g[tr[1]][0], g[tr[2]][0]};
      const double y[3] = {g[tr[0]][1], g[tr[1]][1], g[tr[2]][1]};
      const double c[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2],
        x[0] * y[1] - x[1] * y[0]};
      const double det = c[0] + c[1] + c[2];
      bool good = std::fabs(det) > tiny;
      const double div = good ? det : 1.0;
      const double sol[3] = {c[0] / div, c[1] / div, c[2] / div};
      good = good && sol[0] >= 0 && sol[1] >= 0 && sol[2] >= 0;
      for (int j = 0; j < 3; ++j) {
        lam[C][tr[j]] = good ? sol[j] : 0.0;
      }
      ok[C] = good;
      ++C;
    }
  }
  bool finite[4];
  double f0[4], M0[4];
  for (int p = 0; p < 4; ++p) {
    finite[p] = std::isfinite(M[p]);
    f0[p] = finite[p] ? f[p] : 0.0;
    M0[p] = finite[p] ? M[p] : 0.0;
  }
  double h2 = H[0] * H[0];
  for (int k = 1; k < d; ++k) {
    h2 += H[k] * H[k];
  }
  h2 /= 2;
  double out = kInf;
  for (int c = 0; c < C; ++c) {
    bool good = ok[c];
    for (int p = 0; p < 4; ++p) {
      good = good && !(lam[c][p] > 0 && !finite[p]);
    }
    if (!good) {
      continue;
    }
    const double * l = lam[c];
    const double sf = l[0] * f0[0] + l[1] * f0[1] + l[2] * f0[2] + l[3] * f0[3];
    double sg = 0.0;
    for (int k = 0; k < d; ++k) {
      const double gl = l[0] * g[0][k] + l[1] * g[1][k] + l[2] * g[2][k] + l[3] * g[3][k];
      sg = k ? sg + std::fabs(gl) * H[k] : std::fabs(gl) * H[k];
    }
    const double sm = l[0] * M0[0] + l[1] * M0[1] + l[2] * M0[2] + l[3] * M0[3];
    out = np_min(out, (sf + sg) + sm * h2);
  }
  return out;
}

// _bounds.tetrahedron_bound of one box (m = 4).
double tetrahedron_bound(const double * w, const double * A, const double * H, int d,
  double tiny)
{
  double f[4], g[4][kMaxD], M[4];
  for (int F = 0; F < 4; ++F) {
    const auto & t = kTetra[F];
    Plane pl = plane_of(w, A, d, t[0], t[1], t[2]);
    const double * wa = w + 3 * t[0];
    const double * wo = w + 3 * t[3];
    double D0 = dot3(pl.N0, wa);
    double gD[kMaxD];
    for (int k = 0; k < d; ++k) {
      gD[k] = g_dot(pl, k, wa) + pl.N0[2] * A[d * t[0] + k];
    }
    const double dw[3] = {wo[0] - wa[0], wo[1] - wa[1], wo[2] - wa[2]};
    const double vol = dot3(pl.N0, dw);
    if (F == 0) {
      double reach = 0.0;
      for (int k = 0; k < d; ++k) {
        const double gvol = g_dot(pl, k, dw) + pl.N0[2] * (A[d * t[3] + k] - A[d * t[0] + k]);
        reach = k ? reach + std::fabs(gvol) * H[k] : std::fabs(gvol) * H[k];
      }
      if (!(std::fabs(vol) > reach)) {
        return kInf;                    // the tetrahedron may turn over inside the box
      }
    }
    const double s = vol < 0 ? 1.0 : -1.0;
    for (int k = 0; k < 3; ++k) {
      pl.N0[k] *= s;
      for (int j = 0; j < d; ++j) {
        pl.G[k][j] *= s;
      }
    }
    D0 *= s;
    for (int k = 0; k < d; ++k) {
      gD[k] *= s;
    }
    // _face_taylor
    const double n0 = std::sqrt(dot3(pl.N0, pl.N0));
    const double safe = np_max(n0, tiny);
    f[F] = D0 / safe;
    const double cube = (safe * safe) * safe;
    double gsq = 0.0, shrink = 0.0, dsq = 0.0;
    for (int k = 0; k < d; ++k) {
      g[F][k] = gD[k] / safe - (D0 / cube) * g_dot(pl, k, pl.N0);
    }
    bool first = true;
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < d; ++k) {
        const double sq = pl.G[r][k] * pl.G[r][k];
        gsq = first ? sq : gsq + sq;
        first = false;
      }
    }
    for (int k = 0; k < d; ++k) {
      const double col = std::sqrt(pl.G[0][k] * pl.G[0][k] + pl.G[1][k] * pl.G[1][k] +
        pl.G[2][k] * pl.G[2][k]);
      shrink = k ? shrink + col * H[k] : col * H[k];
      dsq = k ? dsq + gD[k] * gD[k] : gD[k] * gD[k];
    }
    double dh = 0.0;
    for (int k = 0; k < d; ++k) {
      dh = k ? dh + std::fabs(gD[k]) * H[k] : std::fabs(gD[k]) * H[k];
    }
    const double dmax = std::fabs(D0) + dh;
    const double gnorm = std::sqrt(gsq);
    const double nxy = std::hypot(pl.N0[0], pl.N0[1]);
    const double n_min = std::hypot(pl.N0[2], np_max(nxy - shrink, 0.0));
    const double dnorm = std::sqrt(dsq);
    const double m = 2 * dnorm * gnorm / (n_min * n_min) +
      3 * dmax * (gnorm * gnorm) / ((n_min * n_min) * n_min);
    M[F] = (n_min > 0 && std::isfinite(m)) ? m : kInf;
  }
  return lp_min(f, g, M, H, d, tiny);
}

// _bounds.facet_bound_1d of one box (d = 1): the facet planes' closed form over [-h, h].
double facet_bound_1d(const double * w, const double * A, double h, int m,
  const int (*tri)[3], int P, const double * Z, const uint8_t * facet, double tiny)
{
  double out = kInf;
  for (int p = 0; p < P; ++p) {
    Plane pl = plane_of(w, A, 1, tri[p][0], tri[p][1], tri[p][2]);
    double N0[3] = {pl.N0[0], pl.N0[1], pl.N0[2]};
    double N1[3] = {pl.G[0][0], pl.G[1][0], pl.G[2][0]};
    const double sign = dot3(N0, Z + 3 * p) < 0 ? -1.0 : 1.0;
    for (int k = 0; k < 3; ++k) {
      N0[k] *= sign;
      N1[k] *= sign;
    }
    const double q0 = dot3(N0, N0), q1 = 2 * dot3(N0, N1), q2 = dot3(N1, N1);
    auto ratio = [&](double alpha, double beta, double t) {
        const double q = np_max(q0 + q1 * t + q2 * t * t, tiny);
        return (alpha + beta * t) / std::sqrt(q);
      };
    double sup = -kInf;
    for (int i = 0; i < m; ++i) {
      const double alpha = dot3(N0, w + 3 * i);
      const double beta = dot3(N1, w + 3 * i) + N0[2] * A[i];
      const double lo = ratio(alpha, beta, -h), hi = ratio(alpha, beta, h);
      const double den = beta * q1 / 2 - alpha * q2;
      const double crit = -(beta * q0 - alpha * q1 / 2) / den;
      const bool inside = std::isfinite(crit) && std::fabs(crit) < h;
      const double mid = inside ? ratio(alpha, beta, crit) : -kInf;
      sup = np_max(sup, np_max(np_max(lo, hi), mid));
    }
    const double t0 = q2 > 0 ? -q1 / (2 * np_max(q2, tiny)) : 0.0;
    const double tmin = np_min(np_max(t0, -h), h);
    const double qmin = q0 + q1 * tmin + q2 * tmin * tmin;
    if (facet[p] && qmin > tiny) {
      out = np_min(out, sup);
    }
  }
  return out;
}

}  // namespace

void hull_facets(const double * W, int64_t B, int64_t m, const HullTolerances & tol,
  double * Z, double * off, uint8_t * facet)
{
  int tri[kMaxTriples][3];
  const int P = triples(static_cast<int>(m), tri);
  for (int64_t b = 0; b < B; ++b) {
    facets_of(W + 3 * m * b, static_cast<int>(m), tri, P, tol, Z + 3 * P * b, off + P * b,
      facet + P * b);
  }
}

void hull_quality(const double * W, int64_t B, int64_t m, const HullTolerances & tol,
  double * out)
{
  if (m == 4) {
    for (int64_t b = 0; b < B; ++b) {
      out[b] = tetrahedron_quality(W + 12 * b, tol);
    }
    return;
  }
  int tri[kMaxTriples][3];
  const int P = triples(static_cast<int>(m), tri);
  double Z[3 * kMaxTriples], off[kMaxTriples];
  uint8_t facet[kMaxTriples];
  for (int64_t b = 0; b < B; ++b) {
    facets_of(W + 3 * m * b, static_cast<int>(m), tri, P, tol, Z, off, facet);
    double q = kInf;
    for (int p = 0; p < P; ++p) {
      q = np_min(q, facet[p] ? off[p] : kInf);
    }
    out[b] = std::isfinite(q) ? q : 0.0;
  }
}

void force_bound(const double * F, int64_t B, int64_t m, double hull_tol, double * out)
{
  for (int64_t b = 0; b < B; ++b) {
    const double * f = F + 2 * m * b;
    double best = kInf;
    for (int64_t i = 0; i < m; ++i) {
      for (int64_t j = i + 1; j < m; ++j) {
        const double * a = f + 2 * i;
        const double tx = f[2 * j] - a[0], ty = f[2 * j + 1] - a[1];
        double nx = ty, ny = -tx;
        const double length = std::hypot(nx, ny);
        const bool ok = length > 0;
        const double div = ok ? length : 1.0;
        nx /= div;
        ny /= div;
        const double o = nx * a[0] + ny * a[1];
        const double tol = hull_tol * np_max(length, 1.0);
        bool below = ok, above = ok;
        for (int64_t k = 0; k < m; ++k) {
          const double side = (f[2 * k] * nx + f[2 * k + 1] * ny) - o;
          below = below && side <= tol;
          above = above && side >= -tol;
        }
        best = np_min(best, np_min(below ? o : kInf, above ? -o : kInf));
      }
    }
    out[b] = std::isfinite(best) ? best : kInf;
  }
}

void epsilon_bound(const double * W, const double * A, const double * H, int64_t B,
  int64_t m, int64_t d, const HullTolerances & tol, double * out)
{
  int tri[kMaxTriples][3];
  const int mi = static_cast<int>(m), di = static_cast<int>(d);
  const int P = triples(mi, tri);
  double Z[3 * kMaxTriples], off[kMaxTriples];
  uint8_t facet[kMaxTriples];
  for (int64_t b = 0; b < B; ++b) {
    const double * w = W + 3 * m * b;
    const double * a = A + m * d * b;
    const double * h = H + d * b;
    facets_of(w, mi, tri, P, tol, Z, off, facet);
    double v = direction_bound(w, a, h, mi, di, Z, facet, P);
    if (m == 4) {
      v = np_min(v, tetrahedron_bound(w, a, h, di, tol.tiny));
    }
    if (d == 1) {
      v = np_min(v, facet_bound_1d(w, a, h[0], mi, tri, P, Z, facet, tol.tiny));
    }
    out[b] = v;
  }
}

}  // namespace grasp3
