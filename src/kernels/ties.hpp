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

// The tie-break's search of one class product (docs/sweep.md, "Tie-break by direction
// classes"): a bisection on the inscribed radius r whose test asks, for the pairs of the two
// smaller classes, whether J_i(r) + J_j(r) meets the union of the third class's -J_k(r).
// The same arithmetic as grasp3_core.three_finger.ties._Product (the Python reference).
#pragma once

#include <cstdint>
#include <vector>

namespace grasp3
{

// One class in its role: per site, the interval centre v, the half-width w at r = 0, the
// rate k at which the half-width shrinks with r (0 for a point site) and the cap (the site's
// half-width; +inf for a point site: no radius above it).
struct ProductClass
{
  const double * v;
  const double * w;
  const double * k;
  const double * cap;
  int64_t size;
};

struct ProductSearch
{
  std::vector<int64_t> pair_i, pair_j;   // the pairs alive at radius lo (indices in p, q)
  double lo = 0.0;                       // a radius some triple reaches (>= the floor)
  int64_t tests = 0;                     // radius tests made
};

// The pairs (i of p, j of q) that reach a triple of radius >= lo with some k of the third
// class w, lo as large as the bisection finds: from just above `floor` up to `r_max`, while
// the alive pairs times w.size exceed `list_max` and the bracket is wider than `rtol` of r.
// Pairs of two point sites meet only the third class's segments.  No pair alive: lo = floor.
ProductSearch search_product(
  const ProductClass & p, const ProductClass & q, const ProductClass & w, double floor,
  double r_max, int64_t list_max, double rtol);

}  // namespace grasp3
