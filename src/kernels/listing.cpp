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
