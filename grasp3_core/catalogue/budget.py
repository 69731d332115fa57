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
The heuristic constants of recognition: how much work a ``locate`` does, and its thresholds.

Each constant says what it measures and how it was chosen; the measurements are in
docs/catalogue.md ("Benchmark").  Exact tolerances (symmetry, noise floor) are in
:mod:`grasp3_core.tolerances`.
"""

__all__ = ['BATCH_PAIRS', 'COARSE_ITERATIONS', 'COARSE_SAMPLES', 'COARSE_SEGMENTS',
           'CONTACT_WINDOW', 'DESCRIPTOR_HARMONICS', 'FINALISTS', 'FINALIST_RATIO',
           'FINE_ITERATIONS', 'FINE_SAMPLES', 'HALF_NORMAL_QUANTILE', 'HYPOTHESES', 'INLIER_K',
           'MAX_NOISE_RELATIVE', 'MIN_COVERAGE', 'MIN_INLIERS', 'NOISE_QUANTILE',
           'PEAKS_PER_MODEL', 'SCORE_SAMPLES', 'SHORTLIST', 'SIGNATURE_BINS', 'TUKEY_C']

#: Count.  Wedges of the angular signature (a power of two for the FFT): 1.4 degrees each, far
#: below the basin of the refinement; its Fourier magnitudes up to DESCRIPTOR_HARMONICS are
#: exact to rounding.
SIGNATURE_BINS = 256

#: Count.  Fourier harmonics 1..H of the area and moment channels in the index descriptor
#: (with log area and log polar moment: 2 H + 2 numbers per model).
DESCRIPTOR_HARMONICS = 8

#: Count.  Models the index hands to the rotation search: the nearest descriptors.
SHORTLIST = 16

#: Count.  Candidate rotations per model and mirror side kept from the signature correlation
#: (its deepest local minima, one per symmetry class).
PEAKS_PER_MODEL = 4

#: Count.  (model, rotation) hypotheses refined coarsely, best signature distance first.
#: Measured (bench/bench_catalogue.py, 400 observations at 1 mm and 2 mm, 300 in families of
#: look-alikes): 8 and 10 hypotheses, 3 and 4 finalists, 4 and 6 coarse steps, 256 and 512
#: score samples give the same right-part rates within two observations; the smaller budget
#: costs 30 % less.
HYPOTHESES = 8

#: Count.  Hypotheses of distinct poses refined finely and scored in full (and the best
#: hypothesis of another model, the runner-up).
FINALISTS = 3

#: Dimensionless.  A coarse hypothesis goes on to the fine stage only if its cost is within
#: this factor of the best one's: a right fit costs about 0.1 (noise inside the tolerance), a
#: wrong model or pose several times more, a near-duplicate or mirror twin a few tenths more.
FINALIST_RATIO = 3.0

#: Count.  Observation samples (by arc length) of the coarse and the fine refinement, and of
#: the score (both outlines).
COARSE_SAMPLES = 64
FINE_SAMPLES = 256
SCORE_SAMPLES = 256

#: Count.  Edges of the simplified outlines of the coarse stage (models and observation).
COARSE_SEGMENTS = 64

#: Count.  Largest number of (point, edge) pairs one batched refinement step holds in memory
#: at once (about 40 bytes each); a bigger batch runs one hypothesis at a time.
BATCH_PAIRS = 1 << 19

#: Count.  Iterations of the coarse and the fine refinement (Gauss-Newton steps; the fine one
#: stops earlier when a step moves the part by less than the rounding of its coordinates).
COARSE_ITERATIONS = 4
FINE_ITERATIONS = 40

#: Dimensionless (times the robust scale 1.4826 median |r|).  Tukey's biweight cut of the
#: refinement: residuals beyond it (outliers, a missing patch) get no weight.
TUKEY_C = 4.685

#: Fraction, and the half-normal's quantile there.  The noise of a fit is its distances'
#: NOISE_QUANTILE divided by HALF_NORMAL_QUANTILE (the 75th percentile of |N(0, 1)|):
#: robust to a quarter of bad points, and not fooled by an outline exact but for a corner.
NOISE_QUANTILE = 0.75
HALF_NORMAL_QUANTILE = 1.1503

#: Dimensionless (times the noise).  A point of either outline within INLIER_K noise of the
#: other is an inlier (the score's tolerance).
INLIER_K = 3.0

#: Dimensionless (times the fit's tolerance).  The observed points on a contact's model edge
#: within this distance of it give the observed normal there (12 mm at 1 mm of noise: about
#: 25 points, a normal to about a degree).
CONTACT_WINDOW = 4.0

#: Fractions.  A model fits when at least MIN_INLIERS of the observed outline (by length) lies
#: within the tolerance of it and at least MIN_COVERAGE of its outline within the tolerance of
#: the observation.  Measured on 20-part catalogues (docs/catalogue.md, "Acceptance"): at
#: 1 mm noise, a 15 mm missing patch and 3 spikes, 0.85 keeps every right part and takes
#: 2.5 % of unknown plates (those agreeing with a model over 85 % of both outlines); 0.8
#: takes 5.5 %, 0.9 drops right parts at 2 mm noise.
MIN_INLIERS = 0.85
MIN_COVERAGE = 0.85

#: Dimensionless (times the model's diameter).  The noise estimated from a fit is capped here,
#: so that a wrong model cannot widen its own tolerance until everything is an inlier: 1 mm on
#: a 0.1 m part.  Noisier observations need their noise given (``noise``, --outline-noise).
MAX_NOISE_RELATIVE = 0.01
