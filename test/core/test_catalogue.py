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

"""Known parts: exact poses, noisy recognition, mirrors and near-duplicates, unknown parts."""

import math

from grasp3_core import Catalogue, CatalogueError, PlanOptions
from grasp3_core.catalogue import build_model, IDENTITY, Pose
from grasp3_core.catalogue.budget import FINALISTS, HYPOTHESES, INLIER_K, SHORTLIST
from grasp3_core.errors import InvalidParameterError, TooManyVerticesError, UnknownHandError
import numpy as np
import parts
from polygons import with_collinear
import pytest

SYMMETRIC = {name: V * 1.5 for name, (V, _, _) in parts.SYMMETRIC.items()}


@pytest.fixture(scope='module')
def rigid():
    """Every symmetry class and a mirror pair, flips not allowed (no hands: faster)."""
    rng = np.random.default_rng(7)
    models = dict(SYMMETRIC, plate=parts.plate(rng))
    models['plate_mirror'] = parts.mirror(models['plate'])
    return Catalogue.build(models)


@pytest.fixture(scope='module')
def flipping():
    return Catalogue.build(SYMMETRIC, allow_flip=True)


@pytest.fixture(scope='module')
def twenty():
    """Build a 20-part catalogue: near-duplicates, mirror pairs, symmetric parts, plates."""
    models = parts.catalogue_parts(np.random.default_rng(11), 20)
    return models, Catalogue.build(models)


def _pose_error(cat, name, loc, truth):
    """Return the smallest (translation, angle) error of the pose over the symmetry group."""
    V = cat[name].vertices
    c = V.mean(axis=0)
    best = (math.inf, math.inf)
    for g in cat[name].symmetry:
        t = truth @ g
        if t.flipped != loc.pose.flipped:
            continue
        e = (float(np.hypot(*(loc.pose.apply(c) - t.apply(c)))),
             abs(math.remainder(loc.pose.theta - t.theta, 2 * math.pi)))
        best = min(best, e, key=lambda x: x[0] / 0.001 + x[1] / 0.01)
    return best


def _observe(V, pose, rng=None, **noise):
    outline = parts.noisy_outline(V, rng, **noise) if noise else np.asarray(V, dtype=float)
    seen = parts.move(outline, pose.x, pose.y, pose.theta, pose.flipped)
    return seen[::-1] if pose.flipped else seen


@pytest.mark.parametrize('name', sorted(SYMMETRIC) + ['plate', 'plate_mirror'])
def test_noise_free_observations_give_the_exact_pose_of_every_symmetry_class(rigid, name):
    rng = np.random.default_rng(abs(hash(name)) % 1000)
    V = rigid[name].vertices
    for k in range(6):
        truth = Pose(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-math.pi, math.pi))
        seen = _observe(V, truth)
        seen = np.roll(seen[::-1] if k % 2 else seen, k, axis=0)     # any start, either way
        if k == 5:
            seen, _ = with_collinear(seen, rng, k=3)                 # straight vertices
        loc = rigid.locate(seen)
        assert loc.part == name
        dt, dth = _pose_error(rigid, name, loc, truth)
        assert dt < 1e-9 and dth < 1e-9
        assert loc.score.cost < 1e-6 and loc.score.inliers == 1 and loc.score.coverage == 1
        assert len(loc.equivalent_poses) == len(rigid[name].symmetry) - 1


@pytest.mark.parametrize('name', sorted(SYMMETRIC))
def test_with_flips_a_turned_over_part_is_found_flipped_unless_it_has_a_mirror_axis(
        flipping, name):
    rng = np.random.default_rng(3)
    truth = Pose(0.4, -0.3, rng.uniform(-3, 3), True)
    loc = flipping.locate(_observe(flipping[name].vertices, truth))
    assert loc.part == name
    assert _pose_error(flipping, name, loc, truth)[0] < 1e-9
    mirror_axis = any(g.flipped for g in flipping[name].symmetry)
    assert loc.pose.flipped == (not mirror_axis)        # canonical: unflipped when it can be
    assert len(loc.equivalent_poses) == len(flipping[name].symmetry) - 1


def test_the_canonical_pose_is_unflipped_and_nearest_to_zero(rigid):
    V = rigid['D4'].vertices
    loc = rigid.locate(_observe(V, Pose(0.1, 0.2, 1.3)))      # the square turned by 1.3 rad
    # 1.3 - pi/2 is the equivalent pose of smallest |theta|
    assert loc.pose.theta == pytest.approx(1.3 - math.pi / 2, abs=1e-9)
    assert all(abs(p.theta) >= abs(loc.pose.theta) - 1e-12 for p in loc.equivalent_poses)


def test_mirror_images_are_different_parts_unless_flips_are_allowed(rigid):
    V = rigid['plate'].vertices
    loc = rigid.locate(_observe(V, Pose(0.3, 0.1, 0.5, True)))    # turned over
    assert loc.part == 'plate_mirror' and not loc.pose.flipped
    assert loc.candidates[0].part == 'plate' and not loc.candidates[0].fits
    alone = Catalogue.build({'plate': V})
    assert alone.locate(_observe(V, Pose(0.3, 0.1, 0.5, True))).part is None
    both = Catalogue.build({'plate': V, 'plate_mirror': parts.mirror(V)}, allow_flip=True)
    assert both.twins() == [('plate', 'plate_mirror')]
    copies = Catalogue.build({f'copy{k}': parts.move(V, k, 0.0, k) for k in range(5)})
    assert copies.twins() == [('copy0', f'copy{k}') for k in range(1, 5)]
    assert Catalogue.build({'plate': V, 'plate_mirror': parts.mirror(V)}).twins() == []


def test_noisy_observations_give_the_right_part_and_a_pose_within_the_noise(twenty):
    models, cat = twenty
    rng = np.random.default_rng(5)
    wrong = []
    for k, name in enumerate(list(models) * 2):
        truth = Pose(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-3, 3))
        loc = cat.locate(_observe(models[name], truth, rng, noise=0.0005))
        if loc.part != name:
            wrong.append((name, loc.part))
            continue
        dt, dth = _pose_error(cat, name, loc, truth)
        assert dt < 0.001 and dth < math.radians(1.0), (name, dt, math.degrees(dth))
        assert 0.0002 < loc.score.noise < 0.001
        assert loc.score.tolerance == pytest.approx(INLIER_K * loc.score.noise)
    assert wrong == []


def test_outliers_and_a_missing_patch_at_one_millimetre(twenty):
    models, cat = twenty
    rng = np.random.default_rng(6)
    right = 0
    names = list(models) * 3
    for name in names:
        truth = Pose(0.2, -0.1, rng.uniform(-3, 3))
        loc = cat.locate(_observe(models[name], truth, rng, noise=0.001, outliers=3,
                                  patch=0.015))
        right += loc.part == name
        if loc.part == name:
            assert _pose_error(cat, name, loc, truth)[0] < 0.001
            assert loc.score.max_gap < 0.03       # the patch, at most twice its length
    assert right >= 0.95 * len(names)


def test_near_duplicates_are_told_apart(twenty):
    models, cat = twenty
    rng = np.random.default_rng(8)
    for k in range(3):
        for name in (f'dup{k}a', f'dup{k}b'):
            twin = f'dup{k}b' if name.endswith('a') else f'dup{k}a'
            exact = cat.locate(_observe(models[name], Pose(0.1, 0.0, 0.7)))
            assert exact.part == name and exact.margin > 0.01
            assert exact.candidates[0].part == twin
            noisy = cat.locate(_observe(models[name], Pose(0.1, 0.0, 0.7), rng,
                                        noise=0.0005))
            assert noisy.part == name


def test_an_unknown_part_is_no_part_with_the_best_candidates(twenty):
    _, cat = twenty
    rng = np.random.default_rng(9)
    unknown = parts.move(parts.SYMMETRIC['D8'][0] * 2.0, 0.3, 0.3, 0.2)    # a big gear
    loc = cat.locate(unknown)
    assert loc.part is None and loc.pose is None and loc.grasps == {}
    assert loc.candidates and all(not c.fits for c in loc.candidates)
    assert loc.score is not None and loc.score == loc.candidates[0].score
    assert loc.to_dict()['part'] is None
    noisy = parts.move(parts.noisy_outline(parts.plate(rng, 0.2), rng, noise=0.001), 0, 0, 1)
    assert cat.locate(noisy).part is None


def test_an_empty_catalogue_locates_nothing():
    loc = Catalogue([]).locate([[0, 0], [1, 0], [0, 1]])
    assert loc.part is None and loc.score is None and loc.candidates == ()


def test_the_given_noise_sets_the_tolerance(twenty):
    models, cat = twenty
    loc = cat.locate(_observe(models['plate0'], IDENTITY), noise=0.002)
    assert loc.score.noise == 0.002 and loc.score.tolerance == pytest.approx(0.006)
    strict = cat.locate(_observe(models['plate0'], IDENTITY, np.random.default_rng(1),
                                 noise=0.002), noise=1e-5)
    assert strict.part is None             # 2 mm of noise is far outside 3e-5


def test_the_work_of_a_locate_is_bounded(twenty):
    models, cat = twenty
    loc = cat.locate(_observe(models['plate1'], Pose(1, 1, 1)))
    s = loc.stats
    assert s['hypotheses'] <= 4 * SHORTLIST and s['coarse'] <= HYPOTHESES
    assert s['finalists'] <= FINALISTS
    with pytest.raises(TooManyVerticesError):
        cat.locate(parts.noisy_outline(models['plate1'], np.random.default_rng(0),
                                       noise=0.0001, spacing=0.0002), max_vertices=500)


@pytest.mark.parametrize('bad, error', [
    ({'noise': 0.0}, InvalidParameterError), ({'noise': float('nan')}, InvalidParameterError),
    ({'min_inliers': 1.5}, InvalidParameterError), ({'max_candidates': -1},
                                                    InvalidParameterError)])
def test_bad_locate_arguments_are_refused(twenty, bad, error):
    with pytest.raises(error):
        twenty[1].locate([[0, 0], [1, 0], [0, 1]], **bad)


def test_bad_catalogues_are_refused():
    m = build_model('a', [[0, 0], [1, 0], [0, 1]], {})
    with pytest.raises(CatalogueError, match="two models are named 'a'"):
        Catalogue([m, m])
    with pytest.raises(CatalogueError, match='plans for'):
        Catalogue([m], hands={'three-finger': PlanOptions()})
    with pytest.raises(UnknownHandError):
        Catalogue.build({'a': [[0, 0], [1, 0], [0, 1]]}, {'four-finger': PlanOptions()})
    with pytest.raises(InvalidParameterError, match='depends on the part'):
        Catalogue.build({'a': [[0, 0], [1, 0], [0, 1]]},
                        {'three-finger': PlanOptions(center=[0.2, 0.2])})
    with pytest.raises(CatalogueError, match='non-empty string'):
        build_model('', [[0, 0], [1, 0], [0, 1]], {})
    with pytest.raises(CatalogueError, match='does not allow flips'):
        Catalogue([build_model('sq', SYMMETRIC['D4'], {}, allow_flip=True)])


def test_the_noise_floor_of_the_source_keeps_a_cut_corner_within_tolerance(twenty):
    # an outline exact but for one corner cut by 2 mm (a simplified cloud outline): its
    # distances are mostly 0, so only the source's noise floor makes the corner an inlier
    models, cat = twenty
    V = models['plate2']
    a, b = V[-1] - V[0], V[1] - V[0]
    c = 0.004                                                   # 4 mm along both edges
    cut = np.vstack([V[0] + c * a / np.hypot(*a), V[0] + c * b / np.hypot(*b), V[1:]])
    loc = cat.locate(cut, min_noise=0.001)
    assert loc.part == 'plate2' and loc.score.noise >= 0.001
    assert cat.locate(cut).score.noise < loc.score.noise


def test_the_force_closure_check_uses_the_normals_seen_at_the_contacts():
    rng = np.random.default_rng(12)
    V = np.array([[0.0, 0.0], [0.1, 0.0], [0.04, 0.08]])
    cat = Catalogue.build({'tri': V}, {'three-finger': PlanOptions()})
    held = 0
    for k in range(10):
        seen = parts.move(parts.noisy_outline(V, rng, noise=0.001), 0.0, 0.0, 0.3 * k)
        check = cat.locate(seen).grasps['three-finger']['check']
        assert check['within_tolerance']
        held += check['force_closure']
    assert held >= 9           # on the raw 1 mm jags a fixed-centre plan fails most of them
    # a contact whose neighbourhood was seen elsewhere (a 4 mm dent there) is not observed
    stored = cat['tri'].plans['three-finger']
    hidden, inward = np.asarray(stored['contacts'])[0], np.asarray(stored['normals'])[0]
    import shapely
    seen = np.asarray(shapely.Polygon(V).segmentize(0.0005).exterior.coords)[:-1]
    near = np.hypot(*(seen - hidden).T) < 0.012
    seen[near] += 0.004 * inward
    check = cat.locate(seen).grasps['three-finger']['check']
    assert not check['observed'] and not check['force_closure']
    assert check['normal_error'] is None and not check['within_tolerance']
