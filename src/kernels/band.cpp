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

#include "band.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace grasp3
{

namespace
{
constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kInf = std::numeric_limits<double>::infinity();

// slab_chebyshev_radius of one triple, the same arithmetic; for three point sites the radius
// is 2 slab_tol when their lines meet within 1.5 slab_tol (a superset of the reference's
// test), else -1.  *points_only: the triple is three point sites.
double chebyshev(const BandInput & in, int64_t i, int64_t j, int64_t k, bool * points_only)
{
  const double * u = in.u;
  const double cij = std::fabs(u[2 * i] * u[2 * j + 1] - u[2 * i + 1] * u[2 * j]);
  const double cjk = std::fabs(u[2 * j] * u[2 * k + 1] - u[2 * j + 1] * u[2 * k]);
  const double cki = std::fabs(u[2 * k] * u[2 * i + 1] - u[2 * k + 1] * u[2 * i]);
  int64_t a = i, b = j, c = k;
  if (cjk > cij && cjk >= cki) {
    a = j; b = k; c = i;
  } else if (cki > cij && cki > cjk) {
    a = k; b = i; c = j;
  }
  const double det = u[2 * a] * u[2 * b + 1] - u[2 * a + 1] * u[2 * b];
  const double al = (u[2 * c] * u[2 * b + 1] - u[2 * c + 1] * u[2 * b]) / det;
  const double be = (u[2 * a] * u[2 * c + 1] - u[2 * a + 1] * u[2 * c]) / det;
  const double centre = al * in.mid[a] + be * in.mid[b];
  const double H = std::fabs(al) * in.h[a] + std::fabs(be) * in.h[b] + in.h[c];
  const double slack = H - std::fabs(centre - in.mid[c]);
  double weight = 0.0, cap = kInf;
  if (in.h[a] > 0) {
    weight += std::fabs(al);
    cap = std::min(cap, in.h[a]);
  }
  if (in.h[b] > 0) {
    weight += std::fabs(be);
    cap = std::min(cap, in.h[b]);
  }
  if (in.h[c] > 0) {
    weight += 1.0;
    cap = std::min(cap, in.h[c]);
  }
  *points_only = !(weight > 0);
  if (weight > 0) {
    return std::min(slack / weight, cap);
  }
  return slack >= -1.5 * in.slab_tol ? 2 * in.slab_tol : -1.0;
}

// alpha_max_of_angles of three angles in [0, 2 pi).
double alpha3(double x, double y, double z)
{
  if (x > y) {std::swap(x, y);}
  if (y > z) {std::swap(y, z);}
  if (x > y) {std::swap(x, y);}
  return std::max(std::max(y - x, z - y), kTwoPi - (z - x));
}

// Whether the listing at limiting pair (p, q) holds third r (positions in the doubled sorted
// angles, p in [0, n), p < q < r < p + n): the listing's searchsorted bounds as comparisons.
bool lists(const BandInput & in, int64_t p, int64_t q, int64_t r)
{
  const double * A = in.A, * A2 = in.A2;
  if (!(A2[q] >= A[p] + in.g_lo - in.eps)) {
    return false;
  }
  if (!(A2[q] <= A[p] + in.g_hi + in.eps)) {
    return false;
  }
  const double arc = A2[q] - A[p];
  if (!(A2[r] >= A[p] + kTwoPi - arc - in.eps)) {
    return false;
  }
  return A2[r] <= A2[q] + arc + in.eps;
}

inline int64_t search_left(const double * a, int64_t len, double v)
{
  return std::lower_bound(a, a + len, v) - a;
}

inline int64_t search_right(const double * a, int64_t len, double v)
{
  return std::upper_bound(a, a + len, v) - a;
}
}  // namespace

int64_t band_values(
  const BandInput & in, double alpha_sure, bool emit, int64_t p_start, double * state,
  int64_t * out, int64_t cap, int64_t * count)
{
  const int64_t n = in.n;
  const double * A = in.A, * A2 = in.A2;
  int64_t cnt = 0;
  for (int64_t p = p_start; p < n; ++p) {
    const int64_t mark = cnt;
    const int64_t q_lo = std::max(search_left(A2, 2 * n, A[p] + in.g_lo - in.eps), p + 1);
    const int64_t q_hi = std::min(search_right(A2, 2 * n, A[p] + in.g_hi + in.eps), p + n);
    for (int64_t q = q_lo; q < q_hi; ++q) {
      const double arc = A2[q] - A[p];
      const int64_t r0 = std::max(q + 1, search_left(A2, 2 * n, A[p] + kTwoPi - arc - in.eps));
      const int64_t r1 = std::min(p + n, search_right(A2, 2 * n, A2[q] + arc + in.eps));
      const int64_t pq = q >= n ? q - n : q;
      const int64_t i = in.order[p], j = in.order[pq];
      for (int64_t r = r0; r < r1; ++r) {
        const int64_t pr = r >= n ? r - n : r;
        // the other limiting pairs of this triple: (q, r) and (r, p + n)
        if (pq < p && lists(in, pq, r - (q - pq), p + n - (q - pq))) {
          continue;
        }
        if (pr < p && lists(in, pr, p + n - (r - pr), q + n - (r - pr))) {
          continue;
        }
        const double alpha = alpha3(A[p], A[pq], A[pr]);
        if (!(alpha < in.top)) {
          continue;
        }
        if (!emit) {
          if (alpha < state[kBandAlphaAll]) {
            state[kBandAlphaAll] = alpha;
          }
          continue;
        }
        if (alpha > state[kBandNear]) {
          continue;
        }
        const int64_t k = in.order[pr];
        bool points_only = false;
        const double R = chebyshev(in, i, j, k, &points_only);
        if (!(R > 0.5 * in.slab_tol)) {
          continue;
        }
        if (!points_only && R > in.slab_tol + in.r_margin) {      // surely feasible
          if (alpha < state[kBandAlphaSure]) {
            state[kBandAlphaSure] = alpha;
            const double near = std::cos(alpha / 2) - in.rho_tie - in.margin;
            state[kBandNear] = near > 0 ? 2 * std::acos(near) + in.margin : in.top;
          }
          if (alpha <= alpha_sure && R > state[kBandRStar]) {
            state[kBandRStar] = R;
          }
        }
        if (!points_only && R < state[kBandRStar] - in.r_margin) {
          continue;
        }
        if (cnt >= cap) {
          *count = mark;
          return p;
        }
        int64_t x = i, y = j, z = k;
        if (x > y) {std::swap(x, y);}
        if (y > z) {std::swap(y, z);}
        if (x > y) {std::swap(x, y);}
        out[3 * cnt] = x;
        out[3 * cnt + 1] = y;
        out[3 * cnt + 2] = z;
        ++cnt;
      }
    }
  }
  *count = cnt;
  return n;
}

}  // namespace grasp3
