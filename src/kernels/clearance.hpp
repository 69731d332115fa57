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

// The grippers' clearance query (grippers._index.near_clearance): for each segment, the
// smallest signed separation from the part's edges near it, from the edge grid's cells, capped
// (docs/kernels.md, "Clearance"; docs/grippers.md, "Edge index").
#pragma once

#include <cstdint>
#include <vector>

namespace grasp3
{

// The edge grid of grippers._index.EdgeGrid, by pointer (the arrays must outlive it): edge e
// joins P[e] to Q[e], its bounding box is [lo[e], hi[e]]; cell c = ix * ny + iy lists
// edges[start[c] .. start[c + 1]).
struct EdgeGridView
{
  const double * P;
  const double * Q;
  const double * lo;
  const double * hi;
  const int64_t * edges;
  const int64_t * start;
  int64_t n;
  double ox, oy, cell;
  int64_t nx, ny;
  double pad;   // INDEX_PAD * cell, added to every query radius
  double tiny;  // tolerances.TINY, the floor of a squared length
};

struct ClearanceOut
{
  std::vector<double> sep;        // min(separation, cap) per segment
  std::vector<int64_t> witness;   // the edge attaining it (the largest such index), or -1
  int64_t work = 0;               // segment-edge pairs looked at (after the skips)
  std::vector<int64_t> cross_q, cross_e;   // pairs with separation <= 0, by segment, edge
};

// Signed separation of the closed segments A0A1 and B0B1 (geometry.segments.
// segment_separation, the same operations in the same order).
double segment_separation(double ax, double ay, double bx, double by, double cx, double cy,
  double dx, double dy, double tiny);

// The query for B segments S0[k]S1[k] (row-major (B, 2)), caps cap[k], skipped edges
// skip[j * B + k] for j < nskip; crossings listed when want_crossings.
void near_clearance(const EdgeGridView & g, const double * S0, const double * S1,
  const double * cap, int64_t B, const int64_t * skip, int64_t nskip, bool want_crossings,
  ClearanceOut & out);

// grippers._index._all_edges (parts of at most DIRECT_EDGES edges): every edge but the
// skipped for each segment; the witness is the first edge attaining the minimum (numpy's
// argmin: a NaN separation wins and keeps the cap), taken only below the cap; crossings in
// row order; work B * n.
void all_edges(const EdgeGridView & g, const double * S0, const double * S1,
  const double * cap, int64_t B, const int64_t * skip, int64_t nskip, bool want_crossings,
  ClearanceOut & out);

// grippers._index.region_clear for B convex polygons V (B, m, 2) of orientation orient[b]
// (-1, 0, 1): the candidate edges near the segment S0[b]S1[b] within reach[b] (every edge when
// direct), less skip[j * B + b]; clear[b] when none has a point inside the polygon or a
// separation from its sides <= R (strict) or < R.
void region_clear(const EdgeGridView & g, const double * V, int64_t B, int64_t m,
  const double * orient, const double * S0, const double * S1, const double * reach,
  const int64_t * skip, int64_t nskip, double R, bool strict, bool direct, uint8_t * clear);

// parallel_jaw._Corners.blocked for m boxes: v (m, 4, 2) the corner grasps' directions
// (corner 2a + b), base (m, 2, 2) the rule's anchors (the corner's a-th for kinds 0 and 1, its
// b-th for kind 2), q2 (m, 2, 2) the second contacts (kind 0), the edges E0E1 (m, 2 each),
// opmax (m); blocked[k] when every chord (kind 0) or sweep (1, 2) of box k crosses its edge.
void corners_blocked(const double * v, const double * base, const double * q2,
  const double * E0, const double * E1, const double * opmax, int64_t m, int kind,
  double open_hi, uint8_t * blocked);

// parallel_jaw._chain_blocks for m boxes: V (m, 3, 2) the chains' vertices, v and anchor
// (m, 4, 2) the corner grasps' directions and first contacts, ok (m) the boxes to try,
// factors[0 .. steps] the chain's cuts; blocked[k] for box k.
void chain_blocks(const double * V, const double * v, const double * anchor,
  const uint8_t * ok, int64_t m, const double * factors, int64_t steps, double half_open,
  uint8_t * blocked);

// One stage of parallel_jaw.parallel_clearance for one rule (chord: kind 0, sweeps: 1, 2):
// the query of segments S0S1 (grippers._index.near_clearance with crossings, or every edge
// when direct) and the rule's exclusions (_excluded, then _blocked_by_any), box by box.
struct StageRule
{
  const int64_t * t;        // the box of each segment (into StageBoxes)
  const double * m_prev;    // the rule's margin so far per segment
  const double * lip;       // its Lipschitz bound per segment
  double R;                 // the rule's radius (local units; 0 for the chord)
  bool strict;
  bool point_tips;          // the finger radius is 0: the chains are tried too
  int kind;
  // a sweep's (kinds 1, 2) start and far end, the start's, the direction's and the travel's
  // Lipschitz bounds per box (into StageBoxes): its first part is tried against the witness
  const double * a0;
  const double * a1;
  const double * lip_c;
  const double * turn;
  const double * slack;
};

struct StageBoxes
{
  const double * v;         // (B, 4, 2) the corner grasps' directions
  const double * base;      // (B, 2, 2) the rule's anchors
  const double * q1;        // (B, 2, 2) the first contacts (the chains' anchors)
  const double * q2;        // (B, 2, 2) the second contacts
  const double * opmax;     // (B) the corners' largest opening
  const int64_t * E1;       // (B) the contacted edges
  const int64_t * E2;
  double open_hi, half_open, point_tip_clear;
  const double * factors;   // the chain's cuts factors[0 .. steps]
  int64_t steps;
};

struct StageOut
{
  std::vector<double> sep;        // the query's capped separations
  std::vector<double> margin;     // min(m_prev, sep - R)
  std::vector<uint8_t> excluded;  // the rule excludes the box
  int64_t work = 0;
};

void clearance_stage(const EdgeGridView & g, bool direct, const double * S0,
  const double * S1, const double * cap, int64_t m, const int64_t * skip, int64_t nskip,
  const StageRule & rule, const StageBoxes & boxes, StageOut & out);

}  // namespace grasp3
