# One stored hand's best grasp, moved into the located pose, checked on what was seen
# (grasp3_core.catalogue.verify; docs/catalogue.md, "Grasps"). Lengths in metres, angles in
# radians.

# The hand: three-finger, parallel, three-jaw, fingers or fixture (catalogue build --hands).
string hand
# false: nothing was checked (no part located, the model has no grasp for this hand, or the
# grasps were planned on the observation itself); then the fields below are false or NaN.
bool checked
# The farthest contact from the observed outline, and whether it is within the fit's
# tolerance (a contact in a missing patch, or on a feature the part lacks, is not).
float64 max_distance
bool within_tolerance
# Every contact has observed points of its model edge near it (then normal_error is set).
bool observed
# The largest angle between a grasp normal and the normal observed at its contact; NaN when
# not observed.
float64 normal_error
# Three fingers only (false for the other hands): the observed normals positively span the
# plane and the lines through the contacts along them pass within the grasp's tolerance of
# its centre: the fingers, pushing along what was seen, still meet in its disk of centres.
bool force_closure
