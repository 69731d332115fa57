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

// The zone walks along the arrangement's lines (paper, section V), one line at a time: the
// crossings of every non-parallel slab with the line, sorted along it, grouped within T_EPS,
// and put in the walk's event order; the same arithmetic as _Lines.zones in
// grasp3_core/three_finger/sweep.py (docs/kernels.md, "Zones").
#pragma once

#include <cstdint>
#include <vector>

namespace grasp3
{

// Flat copies of the sweep's _Lines and Slabs arrays (CSR lists as pointer and index arrays).
struct ArrangementData
{
  int64_t n = 0;                     // sites (edges)
  std::vector<double> u;             // n x 2: unit edge directions
  std::vector<double> lo, hi;        // n: slab bounds along u
  std::vector<int64_t> edge_class;   // n: direction class of each edge
  std::vector<double> span_lo, span_hi;   // n: slab bounds along the class normal
  std::vector<double> w;             // L x 2: line normals
  std::vector<double> c;             // L: line offsets
  std::vector<int64_t> cls;          // L: line direction classes
  std::vector<int64_t> up_ptr, up_idx, on_ptr, on_idx, own_ptr, own_idx;
  double t_eps = 0.0;
};

// One walk along a line: the sites active all along, then the events in order (site e
// added, e + n removed); ``groups``: the number of distinct crossing points it meets.
struct Zone
{
  std::vector<int64_t> start;
  std::vector<int64_t> seq;
  int64_t groups = 0;
};

class Arrangement
{
public:
  explicit Arrangement(ArrangementData data);

  int64_t lines() const {return static_cast<int64_t>(d_.c.size());}
  int64_t sites() const {return d_.n;}
  bool has_on(int64_t l) const {return d_.on_ptr[l + 1] > d_.on_ptr[l];}
  // The walk on the upper side of line l (walk_on false), or on the line itself.
  void zone(int64_t l, bool walk_on, Zone & out);

private:
  void crossings(int64_t l);

  ArrangementData d_;
  std::vector<int64_t> kinds_;   // 2n: event kind of each column (see zones.cpp)
  std::vector<char> point_;      // n: point sites (hi <= lo)
  // scratch of the current line
  int64_t line_ = -1;
  std::vector<double> t_;         // 2n: crossing position of each column
  std::vector<char> same_;        // n: edge parallel to the line
  struct SortItem
  {
    uint64_t key;
    int64_t col;
  };
  std::vector<SortItem> items_;   // the non-parallel edges' columns with their sort keys
  std::vector<int64_t> order_;    // the same columns, sorted
  std::vector<int64_t> gid_;      // 2n: crossing group of each column
  std::vector<char> own_;         // n: edges with a boundary on the line
  std::vector<int64_t> group_;    // scratch of one group's live columns
};

}  // namespace grasp3
