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

#include "threshold_heap.hpp"

#include <cmath>

namespace grasp3
{

namespace
{
constexpr double kTwoPi = 2.0 * M_PI;
}

double pair_gap(const double * A, int64_t a, int64_t b)
{
  const double d = A[b] - A[a];
  const double e = kTwoPi - d;
  return d <= e ? d : e;
}

ThresholdHeap::ThresholdHeap(const double * A, int64_t K, double top, double low)
: A_(A), K_(K), low_(low), gap_(2 * K + 2), a_(2 * K + 2), b_(2 * K + 2), step_(2 * K + 2)
{
  for (int64_t a = 0; a + 1 < K; ++a) {
    // split: first b > a with d > 2 pi - d
    int64_t lo = a + 1, hi = K;
    while (lo < hi) {
      const int64_t m = (lo + hi) / 2;
      const double d = A[m] - A[a];
      if (d <= kTwoPi - d) {
        lo = m + 1;
      } else {
        hi = m;
      }
    }
    const int64_t split = lo;
    // rising run b in (a, split): the largest b with gap < top
    lo = a + 1;
    hi = split;
    while (lo < hi) {
      const int64_t m = (lo + hi) / 2;
      if (pair_gap(A, a, m) < top) {
        lo = m + 1;
      } else {
        hi = m;
      }
    }
    int64_t b = lo - 1;
    if (b > a) {
      const double g = pair_gap(A, a, b);
      if (g >= low) {
        push(g, a, b, -1);
      }
    }
    // falling run b in [split, K): the smallest b with gap < top
    lo = split;
    hi = K;
    while (lo < hi) {
      const int64_t m = (lo + hi) / 2;
      if (pair_gap(A, a, m) < top) {
        hi = m;
      } else {
        lo = m + 1;
      }
    }
    b = lo;
    if (b < K) {
      const double g = pair_gap(A, a, b);
      if (g >= low) {
        push(g, a, b, 1);
      }
    }
  }
}

void ThresholdHeap::move(int64_t src, int64_t dst)
{
  gap_[dst] = gap_[src];
  a_[dst] = a_[src];
  b_[dst] = b_[src];
  step_[dst] = step_[src];
}

void ThresholdHeap::push(double g, int64_t a, int64_t b, int64_t step)
{
  int64_t i = size_;
  while (i > 0) {
    const int64_t p = (i - 1) / 2;
    if (gap_[p] >= g) {
      break;
    }
    move(p, i);
    i = p;
  }
  gap_[i] = g;
  a_[i] = a;
  b_[i] = b;
  step_[i] = step;
  ++size_;
}

void ThresholdHeap::pop()
{
  --size_;
  const double g = gap_[size_];
  const int64_t a = a_[size_], b = b_[size_], step = step_[size_];
  int64_t i = 0;
  while (true) {
    int64_t c = 2 * i + 1;
    if (c >= size_) {
      break;
    }
    if (c + 1 < size_ && gap_[c + 1] > gap_[c]) {
      ++c;
    }
    if (gap_[c] <= g) {
      break;
    }
    move(c, i);
    i = c;
  }
  if (size_ > 0) {
    gap_[i] = g;
    a_[i] = a;
    b_[i] = b;
    step_[i] = step;
  }
}

void ThresholdHeap::advance()
{
  const double v = gap_[0];
  while (size_ > 0 && gap_[0] == v) {
    const int64_t a = a_[0], b = b_[0], step = step_[0];
    pop();
    const int64_t b2 = b + step;
    if (a < b2 && b2 < K_) {
      const double g = pair_gap(A_, a, b2);
      if (g >= low_) {
        push(g, a, b2, step);
      }
    }
  }
}

}  // namespace grasp3
