# How well a catalogue model fits an observation in its pose (grasp3_core.catalogue.FitScore;
# docs/catalogue.md, "Score"). Lengths in metres. A field that does not apply is NaN: all of
# them in a failed response or for an empty catalogue, margin and pose_margin when nothing
# else reached the final fit.

# The ranking value in [0, 1]: the mean over both outlines (each by arc length) of
# min(d, tolerance)^2 / tolerance^2, d a point's distance to the other outline. About 0.1 for
# the right part, 0 for a perfect fit, 1 when nothing is within the tolerance.
float64 cost
# Root mean square distance of the observed outline's inliers to the model.
float64 rms
# Fraction of the observed outline within the tolerance of the model.
float64 inliers
# Fraction of the model's outline within the tolerance of the observation.
float64 coverage
# The longest run of the model's outline farther than the tolerance (a missing patch, or a
# feature the part lacks).
float64 max_gap
# The outline's noise used: given (the request's noise, catalogue_noise), or estimated from the
# best fit, floored (catalogue_min_noise, a cloud outline's point noise) and capped
# (catalogue_max_noise).
float64 noise
# 3 noise: the distance within which a point counts as fitting.
float64 tolerance
# Median distance of the observed outline to the model.
float64 median
# The next other model's cost minus this one's: how clearly it won.
float64 margin
# The cost of the best pose of the same model that is not a symmetry of this one, minus this
# one's: small for a near-symmetric part.
float64 pose_margin
