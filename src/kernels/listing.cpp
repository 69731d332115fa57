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

#include "listing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace grasp3
{

int64_t count_within(const double * A, int64_t n, double G, double angle_eps)
{
  if (n < 3) {
    return 0;
  }
  const double two_pi = 2.0 * M_PI;
  const double g = G + angle_eps;
  const double d_lo = two_pi - 2.0 * g, d_s = two_pi - g;
  // numpy's searchsorted of A + c, left (first A[j] >= v) or right (first A[j] > v): the
  // values A[i] + c are rounded monotonically, so each search's answer never decreases with
  // i and one pointer per search walks A once (the same answers, in O(n))
  std::vector<int64_t> qlo(n), qhi(n), s(n), t(n);
  int64_t j_lo = 0, j_t = 0, j_s = 0;
  for (int64_t i = 0; i < n; ++i) {
    const double v_lo = A[i] + d_lo, v_t = A[i] + g, v_s = A[i] + d_s;
    while (j_lo < n && A[j_lo] < v_lo) {++j_lo;}
    while (j_t < n && A[j_t] <= v_t) {++j_t;}
    while (j_s < n && A[j_s] < v_s) {++j_s;}
    qlo[i] = std::max<int64_t>(j_lo, i + 1);
    t[i] = j_t;
    qhi[i] = std::max(t[i], qlo[i]);
    s[i] = j_s;
  }
  std::vector<int64_t> c1(n + 1, 0), c2(n + 1, 0);
  for (int64_t q = 0; q < n; ++q) {
    c1[q + 1] = c1[q] + t[q] - (q + 1);
    c2[q + 1] = c2[q] + t[q];
  }
  int64_t total = 0;
  int64_t q0 = 0;   // first q with t[q] >= s[i]: s and t never decrease
  for (int64_t i = 0; i < n; ++i) {
    // q >= s - 1: term t[q] - q - 1
    const int64_t a = std::min(std::max(qlo[i], s[i] - 1), n);
    const int64_t b = std::max(qhi[i], a);
    total += c1[b] - c1[a];
    // q < s - 1 and t[q] >= s: term t[q] - s
    while (q0 < n && t[q0] < s[i]) {++q0;}
    const int64_t a2 = std::min(std::max(qlo[i], q0), n);
    const int64_t b2 = std::max(std::min(qhi[i], s[i] - 1), a2);
    total += c2[b2] - c2[a2] - s[i] * (b2 - a2);
  }
  return total;
}

void list_thirds(
  const SortedSites & s, const PairRuns & runs, const ListingRule & rule,
  std::vector<int64_t> & P, std::vector<int64_t> & Q, std::vector<int64_t> & R,
  std::vector<double> & alpha)
{
  const double two_pi = 2.0 * M_PI;
  for (int64_t x = 0; x < runs.pairs; ++x) {
    const int64_t p = runs.p[x], q = runs.q[x];
    // pair_corners: the parallelogram's corners where both slabs are at their lo (hi) bound
    bool sharp = false;
    double lo_x = 0.0, lo_y = 0.0, hi_x = 0.0, hi_y = 0.0;
    if (rule.corner) {
      const double xi = s.ux[p], yi = s.uy[p], xj = s.ux[q], yj = s.uy[q];
      const double det = xi * yj - yi * xj;
      const double li = s.lo[p], lj = s.lo[q], hi_i = s.hi[p], hj = s.hi[q];
      sharp = std::fabs(det) >= rule.quick_cross_min && (hi_i > li || hj > lj);
      const double d = sharp ? det : 1.0;
      lo_x = (li * yj - lj * yi) / d;
      lo_y = (lj * xi - li * xj) / d;
      hi_x = (hi_i * yj - hj * yi) / d;
      hi_y = (hj * xi - hi_i * xj) / d;
    }
    const double Ap = s.A[p], Aq = s.A[q];
    const int64_t end = runs.start[x] + runs.count[x];
    for (int64_t r = runs.start[x]; r < end; ++r) {
      const double Ar = s.A[r];
      const double gap = std::max(std::max(Aq - Ap, Ar - Aq), two_pi - (Ar - Ap));
      if (sharp) {
        // misses_corners: u_r at the hi corner above hi_r, or at the lo corner below lo_r
        const double top = s.ux[r] * hi_x + s.uy[r] * hi_y;
        const double low = s.ux[r] * lo_x + s.uy[r] * lo_y;
        bool miss = top > s.hi[r] + rule.slab_tol || low < s.lo[r] - rule.slab_tol;
        if (!rule.premise) {
          miss = miss && gap < M_PI - rule.angle_eps;
        }
        if (miss) {
          continue;
        }
      }
      P.push_back(p);
      Q.push_back(q);
      R.push_back(r);
      alpha.push_back(gap);
    }
  }
}

}  // namespace grasp3
