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

#include "ties.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace grasp3
{
namespace
{

// The union of the third class's intervals -J_k(r) (segments only, or all sites), as sorted
// disjoint [start, end] pairs; `order` holds the sites sorted by their interval's start at
// r = 0 of each kind, so that one merge pass per r suffices.
struct Union
{
  std::vector<double> start, end;

  void build(const ProductClass & w, double r, bool segments_only,
    std::vector<std::pair<double, double>> & scratch)
  {
    scratch.clear();
    for (int64_t x = 0; x < w.size; ++x) {
      if (!(w.cap[x] >= r) || (segments_only && !(w.k[x] > 0.0))) {
        continue;
      }
      // the reference's expressions: (-v - w) + k r and (-v + w) - k r
      const double lo = (-w.v[x] - w.w[x]) + w.k[x] * r;
      const double hi = (-w.v[x] + w.w[x]) - w.k[x] * r;
      scratch.emplace_back(lo, hi);
    }
    std::stable_sort(scratch.begin(), scratch.end(),
      [](const auto & a, const auto & b) {return a.first < b.first;});
    start.clear();
    end.clear();
    double reach = -std::numeric_limits<double>::infinity();
    for (const auto & [lo, hi] : scratch) {
      reach = std::max(reach, hi);
      if (start.empty() || lo > end.back()) {
        start.push_back(lo);
        end.push_back(reach);
      } else {
        end.back() = reach;
      }
    }
  }

  // Whether [lo, hi] meets the union: the first interval ending at or after lo starts at or
  // before hi.
  bool meets(double lo, double hi) const
  {
    const auto at = std::lower_bound(end.begin(), end.end(), lo);
    return at != end.end() && start[at - end.begin()] <= hi;
  }
};

}  // namespace

ProductSearch search_product(
  const ProductClass & p, const ProductClass & q, const ProductClass & w, double floor,
  double r_max, int64_t list_max, double rtol)
{
  ProductSearch out;
  Union all, segments;
  std::vector<std::pair<double, double>> scratch;
  std::vector<int64_t> alive_i, alive_j, next_i, next_j;

  // One radius test over the given pairs (all pairs when `every`); keeps those that pass.
  auto test = [&](double r, bool every) {
      ++out.tests;
      all.build(w, r, false, scratch);
      segments.build(w, r, true, scratch);
      next_i.clear();
      next_j.clear();
      auto one = [&](int64_t i, int64_t j) {
          const double cap = std::min(p.cap[i], q.cap[j]);
          if (!(cap >= r)) {
            return;
          }
          const double K = p.k[i] + q.k[j];
          const double V = p.v[i] + q.v[j];
          const double half = (p.w[i] + q.w[j]) - K * r;
          const Union & u = K == 0.0 ? segments : all;
          if (u.meets(V - half, V + half)) {
            next_i.push_back(i);
            next_j.push_back(j);
          }
        };
      if (every) {
        for (int64_t i = 0; i < p.size; ++i) {
          for (int64_t j = 0; j < q.size; ++j) {
            one(i, j);
          }
        }
      } else {
        for (size_t x = 0; x < alive_i.size(); ++x) {
          one(alive_i[x], alive_j[x]);
        }
      }
      return !next_i.empty();
    };

  double lo = std::nextafter(floor, std::numeric_limits<double>::infinity());
  if (!test(lo, true) || !std::isfinite(r_max)) {
    out.lo = floor;
    out.pair_i = next_i;
    out.pair_j = next_j;
    if (!std::isfinite(r_max)) {
      out.pair_i.clear();
      out.pair_j.clear();
    }
    return out;
  }
  alive_i.swap(next_i);
  alive_j.swap(next_j);
  double hi = r_max;
  while (static_cast<int64_t>(alive_i.size()) * w.size > list_max && hi - lo > rtol * hi) {
    const double mid = 0.5 * (lo + hi);
    if (test(mid, false)) {
      lo = mid;
      alive_i.swap(next_i);
      alive_j.swap(next_j);
    } else {
      hi = mid;
    }
  }
  out.lo = lo;
  out.pair_i = std::move(alive_i);
  out.pair_j = std::move(alive_j);
  return out;
}

}  // namespace grasp3
