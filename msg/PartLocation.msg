# Where a known part lies in an observation, with its stored grasps moved there, or the
# finding that no model of the catalogue fits (grasp3_core.Catalogue.locate;
# docs/catalogue.md). All geometry in header.frame_id, metres and radians (REP 103).

# Frame and stamp of the observation (the request's polygon, or the cloud's).
std_msgs/Header header
# The located model's id; '' when no model fits well enough: then pose is the identity,
# flipped false, equivalent_poses, model_outline and grippers empty, and score is the best
# fit's (which did not pass catalogue_min_inliers or catalogue_min_coverage).
string part
# The model's frame where the part lies: position = the model frame's origin, x axis = the
# model's x axis, z axis = the observation plane's normal (the side the request's `up` says;
# default towards +z of the frame), or its opposite when `flipped`. A proper rotation that maps
# a model point (x, y, 0) [m, the catalogue's model frame] onto the part as it lies.
geometry_msgs/Pose pose
# The part is seen turned over (its mirror image); only with a catalogue built --allow-flip.
bool flipped
# The same pose in the observation's in-plane coordinates (x, y [m], theta [rad] in (-pi, pi]),
# as `grasp3 locate --json` prints it; location_json says which coordinates.
geometry_msgs/Pose2D plane_pose
# The other poses under the part's symmetry group (the same convention as pose), and which
# of them are flipped.
geometry_msgs/Pose[] equivalent_poses
bool[] equivalent_flipped
# How well the best model fits.
grasp3/PartScore score
# The other models that reached the final fit, best first (all of them, the best included,
# when part is ''), and their costs.
string[] candidates
float64[] candidate_costs
# The located model's outline where the part lies (its vertices, in order, moved by pose).
geometry_msgs/Polygon model_outline
# Every stored hand's best grasp checked on the observed outline, in the catalogue's order.
grasp3/GraspCheck[] checks
# The three-finger grasp: the model's stored plan moved into the pose (or, with plan_unknown
# when no model fits, planned on the observed outline). When the catalogue stores no
# three-finger plan, or nothing was located or planned: force_closure false, every float NaN.
grasp3/Grasp three_finger
# The gripper grasps (hands parallel and three-jaw), in the catalogue's order, moved (or
# planned) as three_finger; a hand without a feasible grasp has feasible false.
grasp3/GripperGrasp[] grippers
# 'model' (the stored plans, moved), 'observation' (no model fits and plan_unknown: planned on
# the observed outline) or '' (no grasps).
string planned_on
# Models in the catalogue searched.
uint32 n_models
# The JSON object of `grasp3 locate --json` (docs/catalogue.md, "JSON"): the fields above and
# every stored hand's plan (fingers and fixture too) with its checks, in the observation's
# in-plane coordinates: the frame's (x, y) for a polygon parallel to the frame's xy-plane
# (then equal to `grasp3 locate` on the same points), else the fitted plane's (u, v) about
# its origin, and for a cloud the outline's in-plane coordinates (docs/ros.md, "Known parts").
string location_json
