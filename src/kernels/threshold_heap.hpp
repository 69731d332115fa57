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

// The sweep's candidate radii: the distinct pair gaps of the key angles in [low, top), drawn
// largest first from a max-heap of O(K) entries (docs/kernels.md, "Candidate radii").
#pragma once

#include <cstdint>
#include <vector>

namespace grasp3
{

// Gap between keys a < b on the circle: min(d, 2 pi - d) with d = A[b] - A[a].
double pair_gap(const double * A, int64_t a, int64_t b);

// Per key a, the pairs (a, b), b > a, form two monotone runs of gaps (b below the split where
// d passes pi: rising; above it: falling).  Each run is one heap entry at its largest gap
// below ``top``, replaced by the next of its run when popped.
class ThresholdHeap
{
public:
  // Fill the heap from the sorted key angles A[0..K) (kept by pointer: A must outlive it).
  ThresholdHeap(const double * A, int64_t K, double top, double low);

  bool empty() const {return size_ == 0;}
  // The largest gap left (the heap must not be empty).
  double largest() const {return gap_[0];}
  // Drop the largest gap value: every entry equal to it, each replaced by its run's next.
  void advance();
  int64_t size() const {return size_;}

private:
  // Copy entry src (gap, keys and step of its run) to slot dst.
  void move(int64_t src, int64_t dst);
  void push(double g, int64_t a, int64_t b, int64_t step);
  void pop();

  const double * A_;
  int64_t K_;
  double low_;
  int64_t size_ = 0;
  std::vector<double> gap_;
  std::vector<int64_t> a_, b_, step_;
};

}  // namespace grasp3
