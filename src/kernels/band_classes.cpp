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

#include "band_classes.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace grasp3
{
namespace
{
constexpr double kTwoPi = 2.0 * M_PI;

double alpha3(double x, double y, double z)
{
  if (x > y) {std::swap(x, y);}
  if (y > z) {std::swap(y, z);}
  if (x > y) {std::swap(x, y);}
  return std::max(std::max(y - x, z - y), kTwoPi - (z - x));
}

// Whether the listing at limiting pair (p, q) holds third r (triples._listed).
bool lists(const ClassBand & in, int64_t p, int64_t q, int64_t r)
{
  const double * A = in.A, * A2 = in.A2;
  if (!(A2[q] >= A[p] + in.g_lo - in.eps) || !(A2[q] <= A[p] + in.g_hi + in.eps)) {
    return false;
  }
  const double arc = A2[q] - A[p];
  return A2[r] >= A[p] + kTwoPi - arc - in.eps && A2[r] <= A2[q] + arc + in.eps;
}

inline int64_t search_left(const double * a, int64_t len, double v)
{
  return std::lower_bound(a, a + len, v) - a;
}

inline int64_t search_right(const double * a, int64_t len, double v)
{
  return std::upper_bound(a, a + len, v) - a;
}

// The small product of classes (x, y, z), counter-clockwise: each site triple, corner-tested
// with (i, j) as the pair (pair_corners, misses_corners: the same expressions).
void expand(const ClassBand & in, int64_t x, int64_t y, int64_t z, double alpha,
  ClassBandOut & out)
{
  for (int64_t s = in.ptr[x]; s < in.ptr[x + 1]; ++s) {
    const int64_t i = in.members[s];
    for (int64_t t = in.ptr[y]; t < in.ptr[y + 1]; ++t) {
      const int64_t j = in.members[t];
      const double xi = in.ux[i], yi = in.uy[i], xj = in.ux[j], yj = in.uy[j];
      const double det = xi * yj - yi * xj;
      const double li = in.slo[i], lj = in.slo[j], hi_i = in.shi[i], hj = in.shi[j];
      const bool sharp = std::fabs(det) >= in.quick_cross_min && (hi_i > li || hj > lj);
      const double d = sharp ? det : 1.0;
      const double lo_x = (li * yj - lj * yi) / d, lo_y = (lj * xi - li * xj) / d;
      const double hi_x = (hi_i * yj - hj * yi) / d, hi_y = (hj * xi - hi_i * xj) / d;
      for (int64_t v = in.ptr[z]; v < in.ptr[z + 1]; ++v) {
        const int64_t k = in.members[v];
        ++out.expanded;
        if (sharp) {
          const double top = in.ux[k] * hi_x + in.uy[k] * hi_y;
          const double low = in.ux[k] * lo_x + in.uy[k] * lo_y;
          if (top > in.shi[k] + in.slab_tol || low < in.slo[k] - in.slab_tol) {
            continue;
          }
        }
        out.i.push_back(i);
        out.j.push_back(j);
        out.k.push_back(k);
        out.alpha.push_back(alpha);
      }
    }
  }
}
}  // namespace

int64_t band_classes(const ClassBand & in, int64_t p_start, int64_t max_rows,
  ClassBandOut & out)
{
  const int64_t K = in.K;
  const double * A = in.A, * A2 = in.A2;
  for (int64_t p = p_start; p < K; ++p) {
    const int64_t q_lo = std::max(search_left(A2, 2 * K, A[p] + in.g_lo - in.eps), p + 1);
    const int64_t q_hi = std::min(search_right(A2, 2 * K, A[p] + in.g_hi + in.eps), p + K);
    for (int64_t q = q_lo; q < q_hi; ++q) {
      const double arc = A2[q] - A[p];
      const int64_t r0 = std::max(q + 1, search_left(A2, 2 * K, A[p] + kTwoPi - arc - in.eps));
      const int64_t r1 = std::min(p + K, search_right(A2, 2 * K, A2[q] + arc + in.eps));
      const int64_t pq = q >= K ? q - K : q;
      for (int64_t r = r0; r < r1; ++r) {
        const int64_t pr = r >= K ? r - K : r;
        // each triple once: at its listing limiting pair of smallest first position
        if (pq < p && lists(in, pq, r - (q - pq), p + K - (q - pq))) {
          continue;
        }
        if (pr < p && lists(in, pr, p + K - (r - pr), q + K - (r - pr))) {
          continue;
        }
        const double alpha = alpha3(A[p], A[pq], A[pr]);
        if (!(alpha < in.top) || (!in.first && !(alpha >= in.lo)) ||
          (!in.final && !(alpha < in.hi)))
        {
          continue;
        }
        ++out.classes;
        // ascending class order (a rotation of the counter-clockwise one), as the reference
        int64_t x = p, y = pq, z = pr;
        if (x > y) {std::swap(x, y);}
        if (y > z) {std::swap(y, z);}
        if (x > y) {std::swap(x, y);}
        int64_t n[3] = {in.ptr[x + 1] - in.ptr[x], in.ptr[y + 1] - in.ptr[y],
          in.ptr[z + 1] - in.ptr[z]};
        std::sort(n, n + 3);
        const double size = static_cast<double>(n[0]) * n[1] * n[2];
        if (size <= in.list_factor * (static_cast<double>(n[0]) * n[1] + n[2])) {
          expand(in, x, y, z, alpha, out);
        } else {
          out.a.push_back(x);
          out.b.push_back(y);
          out.c.push_back(z);
          out.big_alpha.push_back(alpha);
        }
      }
    }
    if (static_cast<int64_t>(out.i.size()) >= max_rows) {
      return p + 1;
    }
  }
  return K;
}

}  // namespace grasp3
