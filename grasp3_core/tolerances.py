# Copyright 2026 grasp3 maintainers
#
# Redistribution and use in source and binary forms, with or without
# modification, are permitted provided that the following conditions are met:
#
#    * Redistributions of source code must retain the above copyright
#      notice, this list of conditions and the following disclaimer.
#
#    * Redistributions in binary form must reproduce the above copyright
#      notice, this list of conditions and the following disclaimer in the
#      documentation and/or other materials provided with the distribution.
#
#    * Neither the name of the grasp3 maintainers nor the names of its
#      contributors may be used to endorse or promote products derived from
#      this software without specific prior written permission.
#
# THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
# AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
# IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
# ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE
# LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR
# CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF
# SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS
# INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN
# CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE)
# ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
# POSSIBILITY OF SUCH DAMAGE.

"""
Every numerical tolerance of grasp3_core, named once, with its unit and meaning.

Lengths are in *local units*: the polygon shifted to its centroid and scaled to radius 1
(:mod:`grasp3_core.polygon.validation`), so every length tolerance is relative to the part's
size.  Angles are in radians.  Solver modules import their tolerances from here; a change of a
value here is a change of what the solvers call equal, touching, parallel or feasible.
"""

__all__ = [
    'ALPHA_SLACK',
    'ANGLE_EPS',
    'ANGLE_GRID',
    'AREA_TOL',
    'AXIS_TOL',
    'BAND_RHO_SLACK',
    'BAND_SLACK',
    'BOX_MARGIN',
    'CENTER_GROW',
    'CENTER_SLACK',
    'CLEARANCE_CAP_CELLS',
    'CLOSURE_NOISE_FACTOR',
    'CONCURRENCY_TOL',
    'CHAIN_SHRINK',
    'CHAIN_SHRINK_STEPS',
    'CONTACT_INSET',
    'POINT_TIP_CLEAR',
    'CONVEX_TOL',
    'CORNER_PARALLEL_TOL',
    'CORNER_SIN_MIN',
    'COORDINATE_MAX',
    'COS_CAP',
    'DIR_EPS',
    'DIRECTION_PAD',
    'EPSILON_CERTIFY',
    'EPSILON_TIE',
    'FIXTURE_CLEAR_TOL',
    'CLOSING_SLACK',
    'CLOSING_WIDEN',
    'FIXTURE_EPSILON_MIN',
    'FIXTURE_INSET',
    'FIXTURE_MAX_WORK',
    'FIXTURE_PARALLEL_TOL',
    'FIXTURE_PLATE_MAX',
    'FIXTURE_POSE_TOL',
    'FIXTURE_PUSH_MIN',
    'FIXTURE_ROOT_TOL',
    'FORCE_CLOSURE_EPS',
    'GAP_EPS',
    'GRID_CELLS_PER_EDGE',
    'GRIPPER_MAX_EVALUATIONS',
    'GRIPPER_MAX_LIVE_CELLS',
    'HULL_TOL',
    'INDEX_PAD',
    'INDEX_QUERY_CHUNK',
    'INTERVAL_BISECTIONS',
    'INTERVAL_MAX_CELLS',
    'INTERVAL_STEPS',
    'INTERVAL_TOL',
    'LP_EPS',
    'LP_TOL',
    'ORIENT_TOL',
    'POINT_SITE_TOL',
    'RADIUS_MIN',
    'RADIUS_MIN_RELATIVE',
    'RADIUS_RTOL',
    'REFERENCE_SHRINK',
    'REPEAT_TOL',
    'RHO_TIE',
    'PEAK_GAP', 'SEARCH_BATCH',
    'SLAB_TOL',
    'THRESHOLD_SLACK',
    'TIE_BAND',
    'TINY',
    'TOP_MAX',
    'TORQUE_LENGTH_MAX_RELATIVE',
    'TORQUE_LENGTH_MIN_RELATIVE',
    'TRIPLE_PAD',
    'T_EPS',
    'CANDIDATE_ON_EDGE_TOL',
    'FINGER_CLOSURE_MIN',
    'FINGER_COVER_SLACK',
    'FINGER_DIRECTIONS',
    'FINGER_MAX_CANDIDATES',
    'FINGER_MAX_EVALUATIONS',
    'FORCE_RESIDUAL_TOL',
]

# --- polygon validation (grasp3_core.polygon) ------------------------------

#: Local units.  Two vertices closer than this are the same vertex (RepeatedVertexError).
REPEAT_TOL = 1e-12

#: Local units squared (half the |signed area|).  A polygon with area below this, all of whose
#: vertices lie within this distance of one line, has zero area (ZeroAreaError).
AREA_TOL = 1e-12

#: Local units squared (a cross product of edge vectors).  An orientation determinant below
#: this (times the edge lengths, for the spike test) means collinear: touching, not crossing.
ORIENT_TOL = 1e-13

#: Local units.  A rotation or reflection about the centroid that maps every vertex to within
#: this of a vertex is a symmetry of the part (:mod:`grasp3_core.polygon.symmetry`): the
#: planners search one representative per orbit of its images, as for ``REPEAT_TOL``.
SYMMETRY_TOL = 1e-12

#: Local units.  A feasible piece of an edge shorter than this is a single point site
#: (forbidden regions, paper VI.A).
POINT_SITE_TOL = 1e-12

#: Dimensionless (a norm of a unit vector's projection).  Plane fitting uses the frame's x axis
#: as the in-plane u axis unless its projection into the plane is shorter than this (then y).
AXIS_TOL = 1e-6

# --- slabs and force closure (grasp3_core.geometry) ------------------------

#: Radians (2^-44, about 5.7e-14).  Every normal angle is rounded to a multiple of this
#: (:func:`grasp3_core.geometry.normal_angles`): normals that agree to about this are one point
#: of the circle, and all triples of three such direction classes have the same ``alpha_max``
#: bit for bit, so ties are exact and a tie class is a union of products of classes
#: (docs/sweep.md, "Direction classes").  Far below every angle tolerance below.
ANGLE_GRID = 2.0 ** -44

#: Radians.  Force closure needs ``alpha_max < pi - closure_eps`` with ``closure_eps`` at least
#: this (more for parts whose float64 input cannot pin the normals down, see next).
FORCE_CLOSURE_EPS = 1e-12

#: Dimensionless, in units of float64 machine epsilon.  ``closure_eps`` of a part is at least
#: ``CLOSURE_NOISE_FACTOR * eps * extent / shortest edge``: the turn of a normal by input
#: rounding (:func:`grasp3_core.geometry.edge_slabs`), with a wide margin.
CLOSURE_NOISE_FACTOR = 1024

#: Local units.  Open slabs intersect iff their common largest disk has a radius above this.
#: Touching slabs (a shared boundary line or a single common point) are disjoint as open sets.
#: Also: a point's margin inside an open slab must exceed this for the slab to be active there.
SLAB_TOL = 1e-9

#: Relative (times ``max(1, r)``, local units).  The optimal centres of a slab triple's largest
#: disk are thickened by this before clipping, so that a segment of centres is not clipped away.
CENTER_SLACK = 1e-12

#: Local units.  The starting parallelogram of that clipping is grown by this (plus twice the
#: slack), so that no optimal centre lies on its boundary.
CENTER_GROW = 1e-9

#: Two values of ``rho_con`` closer than this are the same optimum (dimensionless).
RHO_TIE = 1e-12

# --- the small LP (grasp3_core.geometry.lp) and convexity ------------------

#: Local units, times the LP's box size ``max(1, B)``.  A constraint violated by less is met.
LP_TOL = 1e-13

#: Dimensionless.  A projected constraint coefficient below this is parallel to the subspace.
LP_EPS = 1e-14

#: Dimensionless (|sin| of the angle between two edge directions).  The LP's quick rejection
#: (:func:`grasp3_core.geometry.lp.common_slab_point`) only uses triples whose edges are
#: pairwise at least this far from parallel (about 6 degrees), so their closed form is
#: well conditioned.
QUICK_CROSS_MIN = 0.1

#: Dimensionless.  ``|cos|`` of the two least parallel slab directions is capped at
#: ``1 - COS_CAP`` when bounding the slab intersection (never divide by zero).
COS_CAP = 1e-16

#: Relative and absolute (local units).  The LP's bounding box is enlarged by this factor and
#: this length, so that the optimum is strictly inside it.
BOX_MARGIN = 1e-9

#: Dimensionless (cross product of unit edge directions).  Interior angles this close to pi
#: count as straight, not reflex, in the convexity test (circular convex parts, paper VI.B).
CONVEX_TOL = 1e-12

# --- rotating triple on the circle, optima (grasp3_core.three_finger) ------

#: Radians.  Slack of the rotating algorithm's interval test (moves rho_con by at most
#: ``RHO_TIE / 4``; :mod:`grasp3_core.three_finger.circular`).
ALPHA_SLACK = 0.5 * RHO_TIE

#: Radians.  Band of ``alpha_max`` around ``alpha*`` that still counts as optimal when listing
#: all optima (exact ties and rounding; :mod:`grasp3_core.three_finger.optima`).
BAND_SLACK = 1e-9

#: Dimensionless (rho_con).  A listed triple of an epsilon band is kept if its rho_con is at
#: least ``rho* - eps - BAND_RHO_SLACK``.
BAND_RHO_SLACK = 1e-12

#: Radians.  Slack of the angle comparisons of the triple listing by normals
#: (:mod:`grasp3_core.three_finger.triples`, there ``_ANGLE_EPS``).
ANGLE_EPS = 1e-12

# --- the arrangement sweep (grasp3_core.three_finger.sweep; there _DIR_EPS etc.) ----

#: Radians.  Arrangement lines with directions closer than this are parallel.
DIR_EPS = 1e-12

#: Radians.  Slack of the sweep's threshold test on angles: a quarter of ANGLE_GRID, so that
#: on the grid's exact gaps the test passes a radius iff an active triple reaches it (the
#: walk's alpha* is exact), whatever the rounding of the arc arithmetic (about 1e-15).
GAP_EPS = ANGLE_GRID / 4

#: Relative (times the radius).  The tie-break's bisection on a class product's inscribed
#: radius stops once its bracket is this narrow (a few ulps above float64 rounding;
#: :mod:`grasp3_core.three_finger.ties`).
RADIUS_RTOL = 1e-15

#: Radians.  The tie-break looks at the class triples whose ``alpha_max`` lies within this of
#: the walk's alpha* (below) and of alpha* plus the width of RHO_TIE in ``alpha_max`` (above:
#: ``2 RHO_TIE / sin(alpha / 2) <= 2.31 RHO_TIE`` for ``alpha >= 2 pi / 3``).
TIE_BAND = 4 * RHO_TIE

#: Relative (times ``max(1, |t|)``, local units along a line).  Crossings along an arrangement
#: line closer than this coincide.
T_EPS = 1e-9

#: Radians.  Pair gaps down to ``2*pi/3 - THRESHOLD_SLACK`` are candidate values of alpha_max
#: (the literal ``1e-9`` of ``_pair_thresholds``).
THRESHOLD_SLACK = 1e-9

# --- friction (grasp3_core.three_finger.friction) --------------------------

#: Relative (times the wrench set's spread).  Coplanarity and supporting planes of the hull of
#: cone wrenches.
HULL_TOL = 1e-12

#: Relative (times ``max(1, |coordinates|)``, input units).  A normal line farther than this from
#: the centre is not concurrent (closure_lower_bound refuses the contacts).
CONCURRENCY_TOL = 1e-7

#: A positive floor for denominators that are zero only in degenerate cases (never a
#: comparison threshold).
TINY = 1e-300

# --- grippers (grasp3_core.grippers; docs/grippers.md) ---------------------------------------

#: Dimensionless (epsilon).  The gripper planners certify their optimum to this: no feasible
#: grasp has an epsilon larger than the reported one by more than this.
EPSILON_CERTIFY = 1e-9

#: Dimensionless (epsilon).  Grasps whose epsilon is this close to the best are tied; the tie
#: goes to the larger smallest robustness interval.
EPSILON_TIE = 1e-9

#: Local units.  Gripper grasps tied in epsilon whose robustness (interval length or centre
#: shift) differs by less than this are tied again: the lexicographically smallest edges win,
#: so that a part's symmetric images choose alike whatever the rounding.
ROBUSTNESS_TIE = 1e-9

#: Local units.  Gripper contacts stay at least this far inside their edge even with a zero
#: finger radius (the edges are open; at a vertex float64 cannot tell touching from crossing).
#: It lowers the certified optimum by at most ``cos(atan mu) * CONTACT_INSET / L``, far below
#: EPSILON_CERTIFY.
CONTACT_INSET = 1e-12

#: Local units.  The chain witness of point tips (finger_radius 0) is tried on every box whose
#: centre's separation from an edge is at most this, not only <= 0: a line through a vertex
#: into the part crosses both edges at their ends, separations of +-1e-17 (hypothesis seed
#: 1835 of test_grippers_perf.py).  A cost threshold: the witness itself is exact.
POINT_TIP_CLEAR = 1e-12

#: Dimensionless.  The chain witness of point tips is also tried on the chain cut to
#: 1 / CHAIN_SHRINK^k of each edge around its middle vertex, k = 1 .. CHAIN_SHRINK_STEPS:
#: boxes of lines that pass through that vertex (some cross one edge, some the other) are
#: excluded once they are that small, instead of being refined along the whole curve of
#: such lines.
CHAIN_SHRINK = 4.0
#: A count: the most cuts of CHAIN_SHRINK tried (4^-12 of an edge: below any box the search
#: refines to).
CHAIN_SHRINK_STEPS = 12

#: Count.  Most work one gripper request may do in its branch and bound (time bound): cells
#: evaluated, each counted once on a convex part and n times (its clearance tests against
#: every edge) on a non-convex one; past it the answer is the best found, ``certified = False``.
GRIPPER_MAX_EVALUATIONS = 200_000_000

#: Count.  Most cells alive at once in that branch and bound (memory bound, same rule).
GRIPPER_MAX_LIVE_CELLS = 2_000_000

#: Count.  A robustness interval is scanned in this many steps from the grasp outwards ...
INTERVAL_STEPS = 256

#: Count.  ... and its ends are then bisected this many times.
INTERVAL_BISECTIONS = 60

#: Relative.  The plain gripper reference (grasp3_core.grippers.reference) shrinks a swept
#: fingertip disk by this before asking shapely whether it overlaps the part (its polygonal
#: buffer and the contact's rounding), and allows this times R^2 of overlap area.
REFERENCE_SHRINK = 1e-6

#: Count per edge.  The gripper planners' edge grid (grasp3_core.grippers._index) has about
#: this many square cells per edge of the part (random stars of 1000 vertices: 2 and 4 cost
#: alike, 1 costs 20 % more).
GRID_CELLS_PER_EDGE = 2

#: Relative (times the grid cell).  Edges are registered, and queries grown, by this much
#: more than their exact reach, so that rounding never drops an edge from a query.
INDEX_PAD = 1e-6

#: Count.  Parts of at most this many edges test clearance against every edge in one call
#: (B x n pairs) instead of through the grid, whose per-call cost is larger there (and
#: without the staged approach paths: one stage).
DIRECT_EDGES = 64

#: Count.  Segments per vectorised edge-grid query (memory bound of one query).
INDEX_QUERY_CHUNK = 4096

#: Count (grid cells).  The clearance of a box is looked up at most this many cells beyond
#: the finger radius: enough to certify a box clear when its Lipschitz bound is below it.
CLEARANCE_CAP_CELLS = 1

#: Count.  Boxes the best-first branch and bound refines per step (the most promising
#: first; one vectorised batch).
SEARCH_BATCH = 8192

#: Absolute (epsilon).  Of the boxes about to be refined whose bound is within this much of
#: their candidate's best value (or of the listing's threshold), the one of largest bound per
#: candidate has its model's peak rated too (the parallel jaw, ``docs/grippers.md``,
#: "Peaks"): on a flat ridge the best value then reaches the ridge's top and the boxes along
#: it drop at once.  Far boxes are not tried (their peaks seldom matter): zigzag band 1000
#: 1.0 -> 0.3 s, jittered regular 1000 as it was.
PEAK_GAP = 1000 * EPSILON_CERTIFY

#: Count.  When a step refines at most this many boxes, each is split into ``SPLIT_WAYS``
#: parts along every side at least half as wide as its widest (else halved along the widest):
#: few boxes mean the number of steps, each a few ms of numpy calls, is the cost, and a
#: four-way split per side takes half as many steps to the certificate's box size.
WIDE_SPLIT_BOXES = 256

#: Count.  Parts per side of that split.
SPLIT_WAYS = 4

#: Local units.  The three-jaw triple listing keeps a triple when its third edge comes this
#: close to the parallelogram of equilateral apexes of the other two (rounding slack; the
#: closed-form range decides exactly afterwards).
TRIPLE_PAD = 1e-9

#: Count.  Edge pairs completed to triples per vectorised step of the three-jaw listing
#: (memory of one grid query; with a deadline, a 32nd of this, checked between steps: on
#: a spiky part of 3000 vertices 8192 pairs take seconds).
TRIPLE_PAIR_CHUNK = 8192

#: Count.  First edges per chunk of that listing (its pairs are listed a chunk at a time;
#: an eighth of this with a deadline).
TRIPLE_BASE_CHUNK = 512

#: Dimensionless (epsilon).  No grasp of any hand has a larger epsilon: the wrenches' forces
#: are unit vectors, so the inscribed ball of their hull has at most radius 1.  The gap of a
#: plan whose candidate listing was cut by its deadline is measured from it.
EPSILON_MAX = 1.0

#: Count.  With a deadline, the boxes of one best-first step are refined in slices of this
#: many (the deadline is checked between them), so that one step never runs long.
SEARCH_STEP_BOXES = 1024

#: Local units (parallel: edge position; three-jaw: tau).  Robustness intervals are certified
#: to this: every point of the reported interval passes every rule, and the true interval of
#: the connected feasible set ends less than this beyond each reported end.
INTERVAL_TOL = 1e-12

#: Count.  Most cells one robustness-interval search may examine per grasp and side (time
#: bound; past it the interval ends at the last certified cell, never too long).
INTERVAL_MAX_CELLS = 1000

#: Count.  Points per round of the robustness interval's search for its first failing point
#: (rounds: about ``log(range / INTERVAL_TOL) / log(INTERVAL_SAMPLES)``, 7 for 64).
INTERVAL_SAMPLES = 64

#: Dimensionless.  The first chain of certified cells towards that point makes each cell this
#: fraction of its distance to it (about 40 cells from 1 down to ``INTERVAL_TOL``) ...
INTERVAL_CHAIN_RATIO = 0.5

#: Dimensionless.  ... and each later chain (after a cell failed to certify) divides the
#: fraction by this (cells near a rule whose Lipschitz bound is steep must be shorter).
INTERVAL_CHAIN_SHRINK = 4.0

#: Dimensionless and count.  With each chain, shorter first cells ``w / INTERVAL_LADDER^j``,
#: j = 1 .. INTERVAL_LADDER_STEPS, are certified in the same call: a grasp whose margins are
#: tiny near it finds its first certified cell in one round instead of one halving per round.
INTERVAL_LADDER = 4.0
#: Count.  The rungs of that ladder per chain (down to ``w / 4^12``, about ``6e-8 w``).
INTERVAL_LADDER_STEPS = 12

#: Count.  Most rounds (a point search and a chain each) per robustness interval side: one
#: or two suffice (a later round searches up to the first cell that would not certify, so a
#: gap the samples missed is found at once) but at a rule's tangency, where the cells stay
#: tiny and the end stays near the grasp anyway (16 rounds: 10-70 % slower three-jaw plans).
INTERVAL_MAX_ROUNDS = 4

#: Radians.  The planners drop an edge pair (triple) when no chord between the allowed parts
#: of two of its edges points within the friction cones; arcs this close still count as
#: meeting (rounding slack: the pruning only ever keeps too much).
DIRECTION_PAD = 1e-9

# --- outlines from points (grasp3_core.outline; docs/inputs.md) ------------------------------

#: Dimensionless (|sin| of the angle between two edge lines).  Two outline edges this close to
#: parallel do not meet at a corner that a cut corner could be restored to.
CORNER_PARALLEL_TOL = 1e-9

#: Dimensionless (a sine).  The sine of a notch tip's half-opening is taken as at least this
#: when the reach of its restoration is computed (a slit is not a corner to restore).
CORNER_SIN_MIN = 1e-3

# --- the range the solver is exact for (input units; see docs/core.md, "Exact range") ---------

#: Input units.  Largest accepted ``|coordinate|`` of a vertex, keep-out point or centre:
#: products of two coordinates (areas, cross products) stay below 1e300, far from overflow.
COORDINATE_MAX = 1e150

#: Input units.  Smallest accepted part radius (largest vertex distance from the centroid):
#: squares of local differences stay normal floats (above 1e-300), never subnormal.
RADIUS_MIN = 1e-150

#: Relative (times the largest ``|coordinate|``).  Smallest accepted part radius relative to
#: its distance from the origin: below it the input's own rounding (2^-53 of a coordinate)
#: exceeds 1e-4 of the part's size, and no tolerance of the solver can speak of it.
RADIUS_MIN_RELATIVE = 1e-12

#: Relative (times the part radius).  Smallest accepted torque length of the friction report:
#: the torque components of the cone wrenches stay within 1e6 of the force components, where
#: the hull computations keep their precision.
TORQUE_LENGTH_MIN_RELATIVE = 1e-6

#: Relative (times the part radius).  Largest accepted torque length of the friction report
#: (torques at least 1e-6 of the forces).
TORQUE_LENGTH_MAX_RELATIVE = 1e6

#: Count.  Largest ``top`` request (the ROS field is a uint32); the listing itself is capped by
#: ``max_grasps``.
TOP_MAX = 2 ** 32 - 1

# --- modular fixtures (grasp3_core.fixtures; docs/fixtures.md) ------------------------------

#: Local units.  A locator's or the clamp tip's contact (the foot of its centre on the edge's
#: line) stays at least this far inside the edge: edges are open, and at a vertex float64 cannot
#: tell touching from missing.
FIXTURE_INSET = 1e-9

#: Local units.  A pin, the plunger or the clamp body overlaps the part's interior when its
#: clearance from the boundary is below its radius by more than this (touching is allowed: a
#: locator touches its own edge at exactly its radius).  Also the slack of "inside the plate"
#: and of the plunger's travel range ``[0, T]``.
FIXTURE_CLEAR_TOL = 1e-9

#: Dimensionless (epsilon).  Four contacts hold the part in form closure when their epsilon
#: exceeds this (epsilon > 0 up to rounding).
FIXTURE_EPSILON_MIN = 1e-9

#: Relative.  Slack of the form-closure sign tests that bound a clamp's feet along its edge
#: (:func:`grasp3_core.fixtures.closure.closing_feet`; their rounding is about 1e-15).
CLOSING_SLACK = 1e-9

#: Local units.  How far :func:`grasp3_core.fixtures.closure.closing_feet` widens each
#: interval of a clamp's feet along its edge.
CLOSING_WIDEN = 1e-7

#: Dimensionless (cross product of unit normals).  Three locator edges whose normals are all
#: within this of parallel (or antiparallel) are skipped: with the clamp they have at most
#: two force directions besides one, never form closure (docs/fixtures.md, "Poses").
FIXTURE_PARALLEL_TOL = 1e-9

#: Relative (times ``1 + |A| + |B| + |D|`` of the pose equation ``A cos + B sin = D``).  A root
#: with ``|D| / hypot(A, B)`` this close to 1 is one (double) root; ``hypot(A, B)`` and ``|D|``
#: both below it make a non-isolated family of poses (counted, then the plan is not
#: complete).  Also the residual allowed of the third locator's line equation.
FIXTURE_ROOT_TOL = 1e-12

#: Radians.  Two poses of one fixture class whose angles differ by less are the same pose.
FIXTURE_POSE_TOL = 1e-7

#: Dimensionless (a dot product of unit vectors).  The plunger pushes into its edge: the
#: plunger direction's component along the edge's inner normal exceeds this.
FIXTURE_PUSH_MIN = 1e-9

#: Count.  Largest plate side in holes (a 1000 x 1000 plate is 25 m at a 25 mm pitch).
FIXTURE_PLATE_MAX = 1000

#: Count.  Default work limit of one fixture search (hole pairs solved plus clamp placements
#: tested); past it the search stops and reports ``complete = False`` (docs/fixtures.md,
#: "Bounds").
FIXTURE_MAX_WORK = 200_000_000

# --- m fingers on preselected points (grasp3_core.fingers; docs/fingers.md) ------------------
# (the optimum is certified to EPSILON_CERTIFY and ties are EPSILON_TIE, as for the grippers)

#: Local units.  An explicit candidate contact farther than this from its edge's line is not
#: on the edge (InvalidCandidateError); nearer, it is projected onto the line.
CANDIDATE_ON_EDGE_TOL = 1e-9

#: Dimensionless (epsilon).  m contacts hold the part in form closure iff their epsilon exceeds
#: this: at or below it the origin is on the hull's boundary up to rounding of the wrenches.
FINGER_CLOSURE_MIN = 1e-12

#: Dimensionless (epsilon).  The branch and bound calls a direction z covered by a wrench w at
#: the threshold t when ``z·w >= t - FINGER_COVER_SLACK``: rounding never prunes a set whose
#: exact epsilon reaches t.
FINGER_COVER_SLACK = 1e-12

#: Count.  Directions of the fixed spherical grid on which the branch and bound tests coverage
#: (more: sharper pruning, more work per node).  600 (10 words per bit set): on m = 6 of 80
#: candidates 0.2-0.7 s against 0.3-1.1 s at 250 (4 words), no better at 1200 (19 words);
#: bench/bench_fingers.py.
FINGER_DIRECTIONS = 600

#: Count.  Default largest number of candidate contacts of one m-finger request (memory and
#: time bound; more raises TooManyCandidatesError).
FINGER_MAX_CANDIDATES = 2000

#: Count.  Default most work of one m-finger request: nodes expanded plus m-sets evaluated;
#: past it the answer is the best found with ``certified = False`` and a gap.
FINGER_MAX_EVALUATIONS = 20_000_000

#: Relative (times ``max(1, sum of forces x largest wrench entry)``, a wrench norm).  The
#: contact forces resisting the worst disturbance must reproduce its unit wrench to within
#: this (else the force solve is refused as a bug); relative, because the forces' sum is
#: ``1 / epsilon`` and the solve's rounding grows with it (float32 inputs give sets with
#: epsilon down to 1e-12).
FORCE_RESIDUAL_TOL = 1e-9

# --- fixture search pruning (grasp3_core.fixtures; docs/fixtures.md, "Speed") ----------------

#: Relative (times ``1 +`` the magnitude of the terms, over the push component for travels).
#: The clamp generator's row and hole ranges are widened by this against rounding: far above
#: the float64 error of the check it feeds (about 1e-15), so it stays a superset of what
#: ``check_clamps`` accepts.
FIXTURE_GEN_SLACK = 1e-9

#: Count (hole triples).  The fixture search gathers the hole triples of consecutive locator
#: edge pairs until at least this many wait, then solves, fits and files them in one set of
#: vectorised steps, in the search's order (memory O(this + one chunk of hole pairs) for the
#: poses and clamp placements; the deadline is checked after each such step).
FIXTURE_BATCH = 2048

#: Relative (times ``1 +`` the magnitude of the terms, local units).  The fixture search's fast
#: filter of hole triples (:func:`grasp3_core.fixtures.poses.feet_may_touch`) widens its
#: root and foot tests by this: far above the rounding of the two ways of solving (about
#: 1e-14) and of the model's accepted residual of a pin off its line (``sqrt(FIXTURE_ROOT_TOL)
#: = 1e-6`` of the terms, which moves a foot along its edge by less when the edges are not
#: near parallel), so it keeps every triple the model accepts.
FIXTURE_FILTER_SLACK = 1e-5

__all__ += ['DIRECT_EDGES', 'EPSILON_MAX', 'FIXTURE_FILTER_SLACK',
            'FIXTURE_GEN_SLACK', 'INTERVAL_CHAIN_RATIO', 'INTERVAL_CHAIN_SHRINK',
            'INTERVAL_LADDER', 'INTERVAL_LADDER_STEPS', 'INTERVAL_MAX_ROUNDS',
            'INTERVAL_SAMPLES', 'PROGRESS_INTERVAL', 'ROBUSTNESS_TIE', 'SEARCH_STEP_BOXES',
            'PIECE_MIN_TIMEOUT', 'SPLIT_FLOOR_WORK', 'SPLIT_WAYS', 'SYMMETRY_TOL',
            'TRIPLE_BASE_CHUNK', 'TRIPLE_PAIR_CHUNK', 'WIDE_SPLIT_BOXES']

# --- anytime planning (grasp3_core.anytime; docs/anytime.md) ---------------------------------

#: Seconds.  Least time between two progress reports of a running plan (the ROS action's
#: feedback rate is at most 1 / this).
PROGRESS_INTERVAL = 0.1

#: Count (the hand's work units).  A split gripper or m-finger plan first searches the whole
#: request this long: its K-th best is every piece's floor, so that a piece of poor candidates
#: prunes them as the whole search would instead of certifying each of them.
SPLIT_FLOOR_WORK = 20_000

#: Seconds.  The least timeout a split plan's pieces get when the split itself used up the
#: request's ``plan_timeout`` (they then stop at once and answer their bounds).
PIECE_MIN_TIMEOUT = 1e-3

__all__ += ['FIXTURE_BATCH', 'FIXTURE_GEN_SLACK']

# --- known parts (grasp3_core.catalogue; docs/catalogue.md) -----------------------------------

#: Relative (times the model's radius about its centroid).  Default tolerance of a model's
#: symmetry group: a rotation or reflection is a symmetry when it moves every vertex to within
#: this of its image.  1e-3 is 50 micrometres on a 0.1 m part: above the DXF reader's snapping
#: (a tenth of its 0.1 mm chord, up to 7 micrometres per vertex) and far below any feature a
#: camera sees (its noise is 0.5 mm or more).
SYMMETRY_TOL_RELATIVE = 1e-3

#: Relative (times the model's radius).  The noise of a fit is at least this, so that a
#: noise-free observation still has a positive tolerance (its residuals are rounding, ~1e-16).
FIT_NOISE_FLOOR = 1e-9

#: Relative (times the model's radius).  The refinement stops when a Gauss-Newton step moves
#: the part by less than this (the exact pose of a noise-free observation is reached to
#: rounding).
FIT_STEP_TOL = 1e-13

#: Dimensionless (times the fit's robust scale).  The refinement also stops when a step moves
#: the part by less than this much of its noise: far below any error that matters.
FIT_STEP_OF_NOISE = 1e-3

#: Relative (times the normal equations' trace).  Damping of a refinement step: keeps the 3x3
#: system solvable when the weighted points cannot fix a rotation (a disk).
FIT_DAMPING = 1e-12

#: Relative (times the outline's radius).  First tolerance of the simplification that gives
#: the coarse stage its simplified outlines (doubled until they have few enough edges).
COARSE_SIMPLIFY_START = 0.002

#: Dimensionless (a score's cost).  Coarse costs below this are as good as exact: every such
#: hypothesis goes on to the fine stage (a noise-free observation of near-duplicates).
EXACT_COST = 1e-3

#: Dimensionless (descriptor units).  Models whose descriptors differ by at most this in every
#: component are checked for being twins: congruent outlines in different poses differ by the
#: wedges' aliasing, about 1e-4 (test/core/test_catalogue_geometry.py).
TWIN_DESCRIPTOR_TOL = 1e-3

#: Relative (times 1 + the largest |coordinate|), and radians.  A pose is the identity when
#: its shift and turn are within this (the first symmetry of a model in a file must be).
POSE_IDENTITY_TOL = 1e-9

__all__ += ['COARSE_SIMPLIFY_START', 'EXACT_COST', 'FIT_DAMPING', 'FIT_NOISE_FLOOR',
            'FIT_STEP_OF_NOISE', 'FIT_STEP_TOL', 'POSE_IDENTITY_TOL', 'SYMMETRY_TOL_RELATIVE',
            'TWIN_DESCRIPTOR_TOL']
