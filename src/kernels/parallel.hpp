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

// The parallel jaw's grasps at given edge positions (grippers.parallel_jaw: parallel_cheap and
// parallel_bound), box by box: the contacts, the chord and the cone-edge wrenches in the
// numpy references' operations and order (grippers._part.wrenches_many, torque_slopes,
// force_hulls), then bounds.hpp's hull quality and bounds, so the same values.
#ifndef GRASP3_KERNELS_PARALLEL_HPP_
#define GRASP3_KERNELS_PARALLEL_HPP_

#include <cstdint>

#include "bounds.hpp"

namespace grasp3
{

// A part's edges in its local frame (grippers._part.Part): edge e starts at A[e] with unit
// direction T[e] and unit inner normal N[e] (row-major (n, 2)); torques are about g, over L;
// the friction cone's half-angle a enters as cos a and sin a.
struct PartView
{
  const double * A;
  const double * T;
  const double * N;
  int64_t n;
  double gx, gy, L, cos_a, sin_a;
};

// For each grasp b of edges E1[b], E2[b] at positions S[b] = (s1, s2): the opening op (the
// contacts' distance), |n_i x d| and n_1 . d, -n_2 . d of the unit chord d (cross1, dot1,
// cross2, dot2), and, when eps is not null, the hull quality of its four cone-edge wrenches.
void parallel_grasps(const PartView & part, const int64_t * E1, const int64_t * E2,
  const double * S, int64_t B, const HullTolerances & tol, double * op, double * cross1,
  double * dot1, double * cross2, double * dot2, double * eps);

// parallel_bound: epsilon_bound of the four wrenches with the contacts moving along their
// edges over boxes of half-widths H (B, 2), and at most the forces' force_bound.
void parallel_bound(const PartView & part, const int64_t * E1, const int64_t * E2,
  const double * S, const double * H, int64_t B, const HullTolerances & tol, double * out);

// grippers._part.chord_directions_meet, before its angles: for each pair (ea[b], eb[b]) of
// edges with allowed parts S0[e] S1[e], the parallelogram of chords' centre C and its four
// corners as the arguments of atan2 (Y, X: (5, B) row-major, C first, then the corners in
// the reference's order), and whether it holds the origin (holds[b]).
void chord_corners(const double * S0, const double * S1, const int64_t * ea,
  const int64_t * eb, int64_t B, double pad, double * Y, double * X, uint8_t * holds);

// ... and after them: A (5, B) the five angles (numpy's arctan2, as the reference takes
// them); whether the corners' arc of directions meets the arc centre[b] +- half[b] (with pad),
// or the parallelogram holds the origin.
void chord_arcs(const double * A, const uint8_t * holds, const double * centre,
  const double * half, int64_t B, double pad, uint8_t * out);

}  // namespace grasp3

#endif  // GRASP3_KERNELS_PARALLEL_HPP_
