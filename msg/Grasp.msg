# An optimal three-finger frictionless grasp of a planar polygon (grasp3_core result).
# All geometry is in header.frame_id, the frame of the input polygon.

std_msgs/Header header            # frame and stamp of the input polygon
bool force_closure                # false: the polygon has no three-finger force-closure grasp
                                  #   (then contacts, edges and forces are empty)
geometry_msgs/Pose[] contacts     # 3 contact poses: position on the edge; x axis = inward normal
                                  #   (finger push direction), z axis = polygon plane normal
uint32[] edges                    # contacted edge indices, input order (edge i joins point i
                                  #   to point (i+1) mod n)
geometry_msgs/Point center        # concurrency point of the normal lines
float64[] forces                  # equilibrium finger forces, sum 1
float64 alpha_max                 # largest gap between contact normals [rad]
float64 rho_con                   # residual radius, sum of forces <= 1
float64 rho_max                   # residual radius, each force <= 1
float64 tolerance                 # radius of the largest disk of centres around `center` [m]

# Friction report (PlanGrasp request mu > 0). All five are NaN when no friction was asked
# (the `polygon` topic path, a request with mu 0) or there is no force-closure grasp.
# Wrench-space units: torques divided by torque_length.
float64 mu                        # friction coefficient used
float64 friction_quality          # exact closure quality Q: radius of the largest ball about
                                  #   the origin in the hull of the friction-cone wrenches
float64 friction_lower_bound      # a lower bound on Q, guaranteed <= friction_quality
float64 friction_paper_bound      # the paper's (corrected) bound; NOT guaranteed <= Q
float64 torque_length             # length dividing torques [m]
