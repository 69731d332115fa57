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

// grippers._intervals._chain_lengths, grasp by grasp (its reference adds every grasp's cell
// in one array round: the same subtractions, minima and doublings).
#include "intervals.hpp"

#include <cmath>
#include <cstdint>

namespace grasp3
{

namespace
{

// numpy's minimum: the first argument on ties, a NaN wins
double np_min(double a, double b) {return (a <= b || std::isnan(a)) ? a : b;}

}  // namespace

void chain_lengths(const double * d, const double * width, const double * ratio,
  const uint8_t * failed, double tol, const int64_t * budget, int64_t B, ChainCells & out)
{
  out.count.assign(B, 0);
  for (int64_t b = 0; b < B; ++b) {
    double rest = d[b], w = width[b], sum = 0.0;
    int64_t n = 0;
    auto cell = [&](double length, bool capped) {
        sum = n ? sum + length : length;
        out.length.push_back(length);
        out.capped.push_back(capped);
        out.end.push_back(sum);
        ++n;
      };
    while (n < budget[b] - 1 && rest > tol) {
      const double cap = ratio[b] * rest;
      const double step = np_min(w, cap);
      cell(step, cap < w);
      rest -= step;
      w = 2 * step;
    }
    if (!failed[b] && rest > 0) {
      cell(rest, false);
    } else if (n == 0) {
      cell(np_min(width[b], d[b]), false);
    }
    out.count[b] = n;
  }
}

}  // namespace grasp3
