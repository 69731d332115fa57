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

// The sweep's walk (paper, section V) over the zones of the arrangement: per addition of a
// site, the candidate radii above the best so far are tested in increasing order, each in
// O(log K), as _walk_python in grasp3_core/three_finger/sweep.py (docs/kernels.md).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "active_keys.hpp"
#include "threshold_heap.hpp"
#include "zones.hpp"

namespace grasp3
{

// Per key the last bound searched in the key angles and its answer (std::lower_bound, or
// std::upper_bound when ``upper``).
class SearchCache
{
public:
  SearchCache(size_t K, bool upper)
  : upper_(upper), value_(K, std::numeric_limits<double>::quiet_NaN()), pos_(K, 0) {}
  int64_t find(const double * A, int64_t K, int64_t key, double v);

private:
  bool upper_;
  std::vector<double> value_;
  std::vector<int64_t> pos_;
};

class Walk
{
public:
  // keys[e]: direction key of site e; A: the keys' angles, increasing; candidate radii are the
  // pair gaps in [low, top); gap_eps: the threshold test's slack (radians).
  Walk(std::vector<int64_t> keys, std::vector<double> A, double top, double low,
    double gap_eps);

  // One walk: the sites active all along, then the events (site e added, e + n removed).
  void row(const int64_t * start, int64_t n_start, const int64_t * seq, int64_t n_seq);
  // Every walk of the arrangement, lines in chunks of ``rows``: per chunk the walks on the
  // upper sides, then those on the lines carrying point sites (the order of _Lines.zones).
  // Adds to ``cells`` and ``events``.
  void lines(Arrangement & arrangement, int64_t rows, int64_t & cells, int64_t & events);

  int64_t passed() const {return passed_;}
  int64_t failed() const {return failed_;}
  bool found() const {return found_;}
  double alpha() const {return alpha_;}
  const int64_t * triple() const {return triple_;}

private:
  void add(int64_t e);

  std::vector<int64_t> keys_;
  std::vector<double> A_;
  int64_t n_;
  double gap_eps_;
  ThresholdHeap heap_;
  ActiveKeys active_;
  SearchCache left_, right_;
  int64_t passed_ = 0, failed_ = 0;
  bool found_ = false;
  double alpha_ = 0.0;
  int64_t triple_[3] = {-1, -1, -1};
};

}  // namespace grasp3
