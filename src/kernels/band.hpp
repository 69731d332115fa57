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

// The tie-break's band valued compiled: the triples of the band of alpha_max listed by their
// limiting pairs (each once), their alpha_max and slab radius computed, and only the possible
// winners passed on, as band_values did in numba (docs/kernels.md, "The band").
#pragma once

#include <cstdint>

namespace grasp3
{

// state slots (they carry over between calls)
constexpr int kBandAlphaAll = 0, kBandAlphaSure = 1, kBandNear = 2, kBandRStar = 3;

struct BandInput
{
  const double * A;        // n: sorted normal angles
  const double * A2;       // 2n: A, then A + 2 pi
  const int64_t * order;   // n: the edge of each sorted position
  const double * u;        // edges x 2: unit directions
  const double * mid;      // edges: slab mid-offsets along u
  const double * h;        // edges: slab half-widths
  int64_t n;
  double g_lo, g_hi;       // the band of alpha_max
  double eps;              // the listing's angle slack (ANGLE_EPS)
  double top;              // force closure: alpha_max < top
  double slab_tol, rho_tie, margin, r_margin;
};

// Pass 1 (emit false): state[kBandAlphaAll] becomes the smallest alpha_max below top in the
// band.  Pass 2 (emit true): writes into out (cap x 3, sorted triples) those that can still be
// the reference's choice, from limiting position p_start on; stops before a position whose
// triples might not fit.  Returns the next position; *count: the triples written.
int64_t band_values(
  const BandInput & in, double alpha_sure, bool emit, int64_t p_start, double * state,
  int64_t * out, int64_t cap, int64_t * count);

}  // namespace grasp3
