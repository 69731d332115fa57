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

// The tie-break's class triples of one sub-band of alpha_max, listed by their limiting pairs
// (each once), with the small products expanded and corner-tested on the spot; the same
// listing, arithmetic and order as grasp3_core.three_finger.ties (_sub_bands, _products with
// the corner test), which stay the reference.
#pragma once

#include <cstdint>
#include <vector>

namespace grasp3
{

struct ClassBand
{
  const double * A;        // K: class angles, increasing, in [0, 2 pi)
  const double * A2;       // 2K: A, then A + 2 pi
  int64_t K;
  double g_lo, g_hi;       // the listing's band (its limiting pairs' arcs)
  double eps;              // the listing's angle slack (ANGLE_EPS)
  double top;              // force closure: alpha_max < top
  double lo, hi;           // the sub-band: alpha_max >= lo unless first, < hi unless final
  bool first, final;
  const int64_t * ptr;     // K + 1: class boundaries in members
  const int64_t * members;  // the sites, class by class
  const double * ux;       // sites: unit directions and slab bounds
  const double * uy;
  const double * slo;
  const double * shi;
  double list_factor;      // a product is small when its size <= this (n_p n_q + n_w)
  double slab_tol, quick_cross_min;
};

struct ClassBandOut
{
  std::vector<int64_t> i, j, k;      // sites of the small products' triples kept (class order)
  std::vector<double> alpha;         // their alpha_max
  std::vector<int64_t> a, b, c;      // the large products' class triples (ascending)
  std::vector<double> big_alpha;
  int64_t classes = 0;               // class triples of the sub-band
  int64_t expanded = 0;              // site triples of small products, before the corner test
};

// From limiting position p_start on, appends to out until it holds max_rows site triples or
// more (after a whole position); returns the next position (K when done).
int64_t band_classes(const ClassBand & in, int64_t p_start, int64_t max_rows,
  ClassBandOut & out);

}  // namespace grasp3
