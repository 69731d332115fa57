# An optimal three-finger frictionless grasp of a planar polygon (grasp3_core result).
# All geometry is in header.frame_id, the frame of the input polygon.

# Frame and stamp of the input polygon.
std_msgs/Header header
# false: the polygon has no three-finger force-closure grasp (then contacts, edges and forces
# are empty).
bool force_closure
# 3 contact poses: position on the edge; x axis = inward normal (finger push direction),
# z axis = polygon plane normal.
geometry_msgs/Pose[] contacts
# Contacted edge indices, input order (edge i joins point i to point (i+1) mod n).
uint32[] edges
# Concurrency point of the normal lines.
geometry_msgs/Point center
# Equilibrium finger forces, sum 1.
float64[] forces
# Largest gap between contact normals [rad].
float64 alpha_max
# Residual radius, sum of forces <= 1.
float64 rho_con
# Residual radius, each force <= 1.
float64 rho_max
# Radius of the largest disk of centres around `center` [m].
float64 tolerance

# Friction report (PlanGrasp request mu > 0). All five are NaN when no friction was asked
# (the `polygon` topic path, a request with mu 0), when there is no force-closure grasp, and
# in a failed response. Wrench-space units: torques divided by torque_length.
# Friction coefficient used.
float64 mu
# Exact closure quality Q: radius of the largest ball about the origin in the hull of the
# friction-cone wrenches.
float64 friction_quality
# A lower bound on Q, guaranteed <= friction_quality.
float64 friction_lower_bound
# The paper's (corrected) bound; NOT guaranteed <= Q.
float64 friction_paper_bound
# Length dividing torques [m].
float64 torque_length
