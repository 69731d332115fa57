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

// The robustness intervals' chains of cells (grippers._intervals._chain_lengths), grasp by
// grasp: the same operations, so the same lengths.
#ifndef GRASP3_KERNELS_INTERVALS_HPP_
#define GRASP3_KERNELS_INTERVALS_HPP_

#include <cstdint>
#include <vector>

namespace grasp3
{

struct ChainCells
{
  std::vector<int64_t> count;   // cells per grasp (at least one)
  std::vector<double> length;   // every grasp's cells in a row
  std::vector<uint8_t> capped;  // the cell was cut to ratio of the distance left
  std::vector<double> end;      // its far end's distance from the grasp's start
};

// For B grasps: d the distance to the target, width the first cell, ratio the cap, failed
// whether the target fails (else a last cell reaches it), tol, budget the most cells.
void chain_lengths(const double * d, const double * width, const double * ratio,
  const uint8_t * failed, double tol, const int64_t * budget, int64_t B, ChainCells & out);

}  // namespace grasp3

#endif  // GRASP3_KERNELS_INTERVALS_HPP_
