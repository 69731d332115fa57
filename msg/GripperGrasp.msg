# One grasp of a planar polygon by a robot gripper (grasp3_core.plan_gripper): a parallel-jaw
# gripper (two fingertips closing along one line) or a centric three-jaw gripper (three tips
# 120 degrees apart on one common radius). Models and the quality epsilon: docs/grippers.md.
# All geometry is in header.frame_id, the frame of the input polygon, in metres and radians
# (REP 103), and lies in the polygon's plane (its fitted plane when the points are not all at
# one z; the plane normal is then oriented towards +z of the frame).
# In a failed service response (success false) every float field is NaN.

uint8 HAND_PARALLEL=0
uint8 HAND_THREE_JAW=1

# Frame and stamp of the input polygon.
std_msgs/Header header
# HAND_PARALLEL or HAND_THREE_JAW.
uint8 hand
# The same hand by name, as the request spells it: 'parallel' or 'three-jaw'.
string hand_name
# false: the polygon has no feasible grasp for this gripper with these settings; then
# contacts, edges, margins and intervals are empty, gripper_pose is the identity at the frame
# origin, epsilon, opening and robustness are 0 and the three-jaw fields NaN.
bool feasible
# The gripper's pose: position = the grasp centre (parallel: the middle of the two contacts;
# three-jaw: the chuck centre); x axis = jaw 1's closing direction (the way it pushes, in
# the plane); z axis = the plane normal; y = z x x.
geometry_msgs/Pose gripper_pose
# Parallel: the distance between the two contacts [m]; three-jaw: the tips' common radius
# (distance of each contact from the chuck centre) [m].
float64 opening
# One pose per jaw (2 or 3), jaw order: position = the contact point on its edge; x axis =
# that jaw's closing direction; z axis = the plane normal. The fingertip disk (radius
# finger_radius) touches the part there and its centre lies finger_radius behind it, along -x.
geometry_msgs/Pose[] contacts
# Contacted edge of each jaw, jaw order (edge i joins point i to point (i+1) mod n of the input
# polygon). Parallel: jaw 1 is on the lower edge index; three-jaw: jaw 1 on the lowest index,
# then counter-clockwise about the plane normal.
uint32[] edges
# The quality: signed distance from the origin to the boundary of the convex hull of the
# contacts' friction-cone edge wrenches, torques divided by the part's radius (its largest
# vertex distance from the area centroid). Dimensionless, > 0 for a feasible grasp.
float64 epsilon
# Coulomb friction coefficient of the fingertips used for this plan.
float64 mu
# Friction-angle margin of each jaw, jaw order: atan(mu) minus the angle between its closing
# direction and the edge's inner normal [rad], > 0.
float64[] margins
# Robustness interval of each jaw on its edge, two points per jaw: intervals[2k] and
# intervals[2k+1] are the ends of jaw k's interval (so 2 x len(contacts) points).
# Parallel: the sub-segment of its edge around its contact where every rule still holds
# with the other contact fixed; three-jaw: the segment its tip sweeps while the gripper turns
# over theta_arc.
geometry_msgs/Point[] intervals
# The tie-breaker between grasps of equal epsilon [m]: parallel, the shortest interval's
# length; three-jaw, center_shift.
float64 robustness
# true: the search finished, no feasible grasp beats this one's epsilon (for a listing: the
# listed ones) by more than gap (1e-9); false: an anytime answer, the search stopped at its
# time limit or work bound and gap bounds what it may have missed. The same for every grasp
# of one response.
bool certified
# See certified (dimensionless, like epsilon).
float64 gap

# Three-jaw only (NaN for a parallel grasp; theta_arc always has 2 values, a bounded sequence
# rather than float64[2] so that it prints as a plain list):
# Turning the gripper about its pose's z axis by any angle in [theta_arc[0], theta_arc[1]]
# [rad] (relative to gripper_pose, so theta_arc[0] <= 0 <= theta_arc[1] up to 1e-9, the
# arc's bisection) keeps a feasible grasp on the same edges (the chuck centre and radius
# follow).
float64[<=2] theta_arc
# Largest offset of the part from the chuck centre, in any in-plane direction, that still
# lands every tip on its edge within the rules [m].
float64 center_shift
# The paper's frictionless residual radius rho_con of the three normals when they are
# concurrent at the chuck centre (then 0.5); NaN when they are not concurrent.
float64 rho_con
