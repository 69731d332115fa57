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

#include "zones.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace grasp3
{

namespace
{
// The event kinds, in the order of events at one crossing: deletions, point sites passing
// (added, then removed), additions.
constexpr int64_t kDel = 0, kPassAdd = 1, kPassDel = 2, kAdd = 3;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// numpy's minimum and maximum: NaN if either is NaN.
inline double np_min(double x, double y)
{
  return (x != x || y != y) ? kNaN : (x < y ? x : y);
}

inline double np_max(double x, double y)
{
  return (x != x || y != y) ? kNaN : (x > y ? x : y);
}

// An unsigned key ordering doubles as numpy sorts them: -0.0 equal to 0.0, every NaN last
// and equal (ties then go by column, as in the stable argsort).
inline uint64_t sort_key(double x)
{
  if (x != x) {
    return ~uint64_t{0};
  }
  if (x == 0.0) {
    x = 0.0;
  }
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return (b >> 63) ? ~b : (b | (uint64_t{1} << 63));
}
}  // namespace

Arrangement::Arrangement(ArrangementData data)
: d_(std::move(data))
{
  const int64_t n = d_.n;
  kinds_.resize(2 * n);
  point_.resize(n);
  for (int64_t e = 0; e < n; ++e) {
    point_[e] = d_.hi[e] <= d_.lo[e];
    kinds_[e] = point_[e] ? kPassAdd : kAdd;
    kinds_[e + n] = point_[e] ? kPassDel : kDel;
  }
  t_.resize(2 * n);
  same_.resize(n);
  gid_.resize(2 * n);
  own_.assign(n, 0);
  items_.reserve(2 * n);
  order_.reserve(2 * n);
}

void Arrangement::crossings(int64_t l)
{
  if (line_ == l) {
    return;
  }
  line_ = l;
  const int64_t n = d_.n;
  const double w0 = d_.w[2 * l], w1 = d_.w[2 * l + 1], c = d_.c[l];
  const double d0 = w1, d1 = -w0;       // the line's direction
  const int64_t k = d_.cls[l];
  items_.clear();
  for (int64_t f = 0; f < n; ++f) {
    same_[f] = d_.edge_class[f] == k;
    if (same_[f]) {
      t_[f] = t_[f + n] = kInf;
      continue;
    }
    const double u0 = d_.u[2 * f], u1 = d_.u[2 * f + 1];
    const double a = d0 * u0 + d1 * u1;       // speed of u_f.x along the line
    const double b = c * (w0 * u0 + w1 * u1);     // u_f.x at the line's foot c w
    const double t1 = (d_.lo[f] - b) / a;
    const double t2 = (d_.hi[f] - b) / a;
    t_[f] = np_min(t1, t2);
    t_[f + n] = np_max(t1, t2);
    items_.push_back({sort_key(t_[f]), f});
    items_.push_back({sort_key(t_[f + n]), f + n});
  }
  // Parallel edges' columns (at +inf, never live) are left out of the sort: they sort after
  // every finite crossing and join the +inf group without a break, so no other column's group
  // changes.
  std::sort(items_.begin(), items_.end(), [](const SortItem & x, const SortItem & y) {
      return x.key < y.key || (x.key == y.key && x.col < y.col);
    });
  order_.resize(items_.size());
  for (size_t p = 0; p < items_.size(); ++p) {
    order_[p] = items_[p].col;
  }
  int64_t g = 0;
  for (size_t p = 0; p < order_.size(); ++p) {
    const double t = t_[order_[p]];
    if (p == 0) {
      g = 1;
    } else {
      const double diff = t - t_[order_[p - 1]];
      const double scale = np_max(1.0, std::fabs(t));
      if (diff > d_.t_eps * scale) {
        ++g;
      }
    }
    gid_[order_[p]] = g;
  }
}

void Arrangement::zone(int64_t l, bool walk_on, Zone & out)
{
  crossings(l);
  const int64_t n = d_.n;
  auto live = [&](int64_t f) {
      if (same_[f]) {
        return false;
      }
      if (!point_[f]) {
        return gid_[f] < gid_[f + n];                  // crosses in more than a point
      }
      return walk_on && std::isfinite(t_[f]);          // a point site on the line
    };
  out.seq.clear();
  out.groups = 0;
  size_t p = 0;
  while (p < order_.size()) {
    size_t q = p;
    const int64_t g = gid_[order_[p]];
    group_.clear();
    while (q < order_.size() && gid_[order_[q]] == g) {
      const int64_t j = order_[q];
      if (live(j < n ? j : j - n)) {
        group_.push_back(j);
      }
      ++q;
    }
    if (!group_.empty()) {
      ++out.groups;
      // at one crossing point: by kind, then by column (the stable argsort of 4 gid + kind)
      std::sort(group_.begin(), group_.end(), [this](int64_t i, int64_t j) {
          return kinds_[i] < kinds_[j] || (kinds_[i] == kinds_[j] && i < j);
        });
      out.seq.insert(out.seq.end(), group_.begin(), group_.end());
    }
    p = q;
  }
  // start set: the parallel slabs containing the line (not those bounded by it), then the
  // edges above it bounded by it (upper side) or its point sites (on the line)
  out.start.clear();
  for (int64_t x = d_.own_ptr[l]; x < d_.own_ptr[l + 1]; ++x) {
    own_[d_.own_idx[x]] = 1;
  }
  const double c = d_.c[l];
  for (int64_t e = 0; e < n; ++e) {
    if (same_[e] && !own_[e] && d_.span_lo[e] < c && c < d_.span_hi[e]) {
      out.start.push_back(e);
    }
  }
  for (int64_t x = d_.own_ptr[l]; x < d_.own_ptr[l + 1]; ++x) {
    own_[d_.own_idx[x]] = 0;
  }
  const std::vector<int64_t> & ptr = walk_on ? d_.on_ptr : d_.up_ptr;
  const std::vector<int64_t> & idx = walk_on ? d_.on_idx : d_.up_idx;
  out.start.insert(out.start.end(), idx.begin() + ptr[l], idx.begin() + ptr[l + 1]);
}

}  // namespace grasp3
