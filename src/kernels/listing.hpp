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

// The shortcut's listing of triples by their normals, past the pair arithmetic: each pair's
// run of thirds expanded, the corner test applied, alpha_max read off the sorted positions.
// The same arithmetic as AngleIndex.triples_and_alpha_within with misses_corners
// (grasp3_core.three_finger.triples, grasp3_core.geometry.slabs), which stay the reference.
#pragma once

#include <cstdint>
#include <vector>

namespace grasp3
{

// The sites in increasing normal angle: angles in [0, 2 pi), unit directions, slab bounds.
struct SortedSites
{
  const double * A;
  const double * ux;
  const double * uy;
  const double * lo;
  const double * hi;
  int64_t n;
};

// Runs of thirds: pair x lists the positions start[x] .. start[x] + count[x] - 1 after p[x] < q[x].
struct PairRuns
{
  const int64_t * p;
  const int64_t * q;
  const int64_t * start;
  const int64_t * count;
  int64_t pairs;
};

struct ListingRule
{
  bool corner;           // drop triples whose third slab surely misses the pair's parallelogram
  bool premise;          // every listed gap is below pi (else checked per triple)
  double angle_eps;      // ANGLE_EPS
  double slab_tol;       // SLAB_TOL
  double quick_cross_min;  // QUICK_CROSS_MIN: a pair is sharp from this |sin| on
};

// Number of triples p < q < r of sorted positions whose three normal gaps are at most
// G + angle_eps: AngleIndex.count_within's window arithmetic (searches on A[p] + constants,
// two prefix sums), in the same floating-point operations.
int64_t count_within(const double * A, int64_t n, double G, double angle_eps);

// Appends the triples kept (sorted positions p, q, r) and their alpha_max.
void list_thirds(
  const SortedSites & s, const PairRuns & runs, const ListingRule & rule,
  std::vector<int64_t> & P, std::vector<int64_t> & Q, std::vector<int64_t> & R,
  std::vector<double> & alpha);

}  // namespace grasp3
