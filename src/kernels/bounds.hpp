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

// The gripper searches' epsilon evaluations and bounds (grippers._bounds and
// geometry.wrenches.hull_quality_many), box by box: the same floating-point operations in the
// same order as the numpy references, so the same values.  Point sets are row-major
// (B, m, 3) wrenches [F_x, F_y, tau] or (B, m, 2) forces; m < 8 (numpy sums a point set's
// mean pairwise from 8 points on).
#ifndef GRASP3_KERNELS_BOUNDS_HPP_
#define GRASP3_KERNELS_BOUNDS_HPP_

#include <cstdint>

namespace grasp3
{

struct HullTolerances
{
  double hull_tol;  // tolerances.HULL_TOL
  double tiny;      // tolerances.TINY
};

// geometry.wrenches.hull_facets_many: for each of the C(m, 3) triples (lexicographic) the
// outward unit normal Z (B, P, 3), support value off (B, P) and whether it is a facet (B, P).
void hull_facets(const double * W, int64_t B, int64_t m, const HullTolerances & tol,
  double * Z, double * off, uint8_t * facet);

// geometry.wrenches.hull_quality_many: tetrahedra (m = 4) by their four faces, else the
// smallest facet offset (0 where no facet).
void hull_quality(const double * W, int64_t B, int64_t m, const HullTolerances & tol,
  double * out);

// grippers._bounds.force_bound of forces F (B, m, 2).
void force_bound(const double * F, int64_t B, int64_t m, double hull_tol, double * out);

// grippers._bounds.epsilon_bound of wrenches W (B, m, 3) whose torques move with slopes
// A (B, m, d) over boxes of half-widths H (B, d): the direction bound, the tetrahedron bound
// (m = 4) and the one-parameter facet bound (d = 1), the least of those that apply.
void epsilon_bound(const double * W, const double * A, const double * H, int64_t B,
  int64_t m, int64_t d, const HullTolerances & tol, double * out);

}  // namespace grasp3

#endif  // GRASP3_KERNELS_BOUNDS_HPP_
