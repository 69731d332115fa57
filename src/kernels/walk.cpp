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

#include "walk.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace grasp3
{

namespace
{
constexpr double kTwoPi = 2.0 * M_PI;

// Python's float x % y (the result takes the sign of y).
inline double py_mod(double x, double y)
{
  double m = std::fmod(x, y);
  if (m != 0.0) {
    if ((y < 0) != (m < 0)) {
      m += y;
    }
  } else {
    m = std::copysign(0.0, y);
  }
  return m;
}

// x % 2 pi as Python computes it, without fmod on the walk's range: for -2 pi < x < 4 pi the
// remainder is x, x + 2 pi (the same rounded addition) or x - 2 pi (exact: Sterbenz).
inline double mod_two_pi(double x)
{
  if (x > 0.0 && x < kTwoPi) {
    return x;
  }
  if (x < 0.0 && x > -kTwoPi) {
    return x + kTwoPi;
  }
  if (x >= kTwoPi && x < 2.0 * kTwoPi) {
    return x - kTwoPi;
  }
  return py_mod(x, kTwoPi);
}

// std::lower_bound and std::upper_bound on doubles, without branches in the loop.
int64_t lower_index(const double * A, int64_t K, double v)
{
  const double * base = A;
  int64_t len = K;
  while (len > 1) {
    const int64_t half = len / 2;
    base = base[half - 1] < v ? base + half : base;
    len -= half;
  }
  return (base - A) + (len == 1 && *base < v);
}

int64_t upper_index(const double * A, int64_t K, double v)
{
  const double * base = A;
  int64_t len = K;
  while (len > 1) {
    const int64_t half = len / 2;
    base = !(v < base[half - 1]) ? base + half : base;
    len -= half;
  }
  return (base - A) + (len == 1 && !(v < *base));
}
}  // namespace

int64_t SearchCache::find(const double * A, int64_t K, int64_t key, double v)
{
  // the walk's bounds move one way per key (G only decreases): scan a few steps from the
  // last answer, else search; either way exactly std::lower_bound (upper_bound)
  constexpr int kScan = 4;
  int64_t pos = pos_[key];
  const double last = value_[key];
  value_[key] = v;
  if (v == last) {
    return pos;
  }
  if (upper_) {
    if (v < last) {
      for (int s = 0; s < kScan && pos > 0 && v < A[pos - 1]; ++s) {
        --pos;
      }
      if (pos == 0 || !(v < A[pos - 1])) {
        return pos_[key] = pos;
      }
      return pos_[key] = upper_index(A, pos, v);
    }
    return pos_[key] = upper_index(A, K, v);
  }
  if (v > last) {
    for (int s = 0; s < kScan && pos < K && A[pos] < v; ++s) {
      ++pos;
    }
    if (pos == K || !(A[pos] < v)) {
      return pos_[key] = pos;
    }
    return pos_[key] = pos + lower_index(A + pos, K - pos, v);
  }
  return pos_[key] = lower_index(A, K, v);
}

Walk::Walk(
  std::vector<int64_t> keys, std::vector<double> A, double top, double low, double gap_eps)
: keys_(std::move(keys)), A_(std::move(A)), n_(static_cast<int64_t>(keys_.size())),
  gap_eps_(gap_eps), heap_(A_.data(), static_cast<int64_t>(A_.size()), top, low),
  active_(static_cast<int64_t>(A_.size()), n_), left_(A_.size(), false),
  right_(A_.size(), true)
{
}

void Walk::add(int64_t e)
{
  const int64_t k = keys_[e];
  active_.insert(e, k);
  const double theta = A_[k];
  const double * A = A_.data();
  const int64_t K = static_cast<int64_t>(A_.size());
  while (!heap_.empty()) {             // threshold tests, increasing radius
    const double G = heap_.largest() + gap_eps_;
    const int64_t left = left_.find(A, K, k, mod_two_pi(theta - G));
    const int64_t lp = active_.next_from(left);
    if (lp != k) {
      const int64_t right = right_.find(A, K, k, mod_two_pi(theta + G)) - 1;
      const int64_t rp = active_.prev_from(right);
      if (rp != k && mod_two_pi(A[lp] - A[rp]) <= G) {
        ++passed_;
        found_ = true;
        alpha_ = heap_.largest();
        triple_[0] = e;
        triple_[1] = active_.head(lp);
        triple_[2] = active_.head(rp);
        heap_.advance();
        continue;
      }
    }
    ++failed_;
    break;
  }
}

void Walk::row(const int64_t * start, int64_t n_start, const int64_t * seq, int64_t n_seq)
{
  active_.clear();
  for (int64_t s = 0; s < n_start; ++s) {
    active_.insert(start[s], keys_[start[s]]);
  }
  for (int64_t j = 0; j < n_seq; ++j) {
    const int64_t x = seq[j];
    if (x >= n_) {                       // deletion: rho~ cannot improve
      active_.erase(x - n_, keys_[x - n_]);
    } else {
      add(x);
    }
  }
}

void Walk::lines(Arrangement & arrangement, int64_t rows, int64_t & cells, int64_t & events)
{
  Zone zone;
  const int64_t L = arrangement.lines();
  rows = std::max<int64_t>(rows, 1);
  for (int64_t s = 0; s < L; s += rows) {
    const int64_t end = std::min(L, s + rows);
    for (int pass = 0; pass < 2; ++pass) {
      const bool walk_on = pass == 1;
      for (int64_t l = s; l < end; ++l) {
        if (walk_on && !arrangement.has_on(l)) {
          continue;
        }
        arrangement.zone(l, walk_on, zone);
        cells += 1 + (walk_on ? 2 * zone.groups : zone.groups);
        events += static_cast<int64_t>(zone.seq.size());
        row(zone.start.data(), static_cast<int64_t>(zone.start.size()), zone.seq.data(),
          static_cast<int64_t>(zone.seq.size()));
      }
    }
  }
}

}  // namespace grasp3
