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
Outline extraction from clouds of known parts: accuracy, silhouettes, bounds, errors, grasps.

The clouds (test/clouds.py) are top faces of extruded parts 0.1 m across, 10,000 points, with
Gaussian noise, outliers, missing patches inside the face, NaN rows, with and without the table.
Stated claims (docs/inputs.md): the outline is within ``4 * noise + 8 * spacing`` (Hausdorff) of
the true polygon; the planned contacts lie within that distance of the true boundary; at the
planned centre the true part has a force-closure grasp whose rho_con is within 0.05 (triangle,
pentagon) or 0.25 (a notched hexagon: a jag of its notch wall offers a normal; measured 0.23).
The optimum itself can jump: a rectangle and an L-shape have no grasp, their noisy outlines do.
"""

from __future__ import annotations

import math

import clouds as cl
from grasp3_core import Grasp3Error, plan, PlanOptions, validate_polygon
from grasp3_core.errors import OutlineError
from grasp3_core.outline import extract as extract_module
from grasp3_core.outline import extract_outline, fit_support_plane
import numpy as np
import pytest
import shapely

NOISES = (0.0, 0.0005, 0.001, 0.002)


def _bound(o, noise: float) -> float:
    return 4 * noise + 8 * o.spacing


def _true_in_plane(o, V, rotation, shift) -> np.ndarray:
    """Map the true polygon, at the outline's height, into the outline's in-plane coordinates."""
    h = o.height
    P = np.column_stack([V, np.full(len(V), h)]) @ rotation.T + shift
    return o.plane.to_plane(P)


@pytest.mark.parametrize('name', sorted(cl.PARTS))
@pytest.mark.parametrize('noise', NOISES)
@pytest.mark.parametrize('table', [False, True])
def test_outline_of_a_noisy_cloud_is_within_the_stated_hausdorff_distance(name, noise, table):
    V = cl.PARTS[name]
    R, t = cl.pose(angle=0.7, tilt=0.3, shift=(0.4, -0.2, 0.9))
    P = cl.top_face_cloud(V, noise=noise, table=table, outliers=50, holes=2, nans=30,
                          rotation=R, shift=t, seed=3)
    if table:
        o = extract_outline(P)
    else:
        n = R @ [0.0, 0.0, 1.0]
        o = extract_outline(P, plane=[*n, -float(n @ t)])
    validate_polygon(o.vertices)
    assert shapely.Polygon(o.vertices).exterior.is_ccw
    truth = _true_in_plane(o, V, R, t)
    assert cl.hausdorff(truth, o.vertices) <= _bound(o, noise)
    assert o.counts['skipped'] == 30
    assert abs(o.height - 0.015) <= 3 * noise + 1e-4     # half the 0.03 m height
    assert np.allclose(o.plane.points, o.plane.to_space(o.vertices))
    assert abs(abs(o.support[:3] @ (R @ [0.0, 0.0, 1.0])) - 1) < 1e-3


@pytest.mark.parametrize('table', [False, True])
@pytest.mark.parametrize('noise', [0.0005, 0.001, 0.002])
def test_noise_estimate_is_within_fifteen_percent(table, noise):
    P = cl.top_face_cloud(cl.PARTS['pentagon'], noise=noise, table=table, seed=5)
    o = extract_outline(P) if table else extract_outline(P, plane=[0, 0, 1, 0])
    assert abs(o.noise - noise) <= 0.15 * noise


def test_the_outline_of_a_non_convex_part_is_its_silhouette():
    V = cl.L_SHAPE
    P = cl.top_face_cloud(V, noise=0.0005, table=True, seed=2)
    concave = extract_outline(P)
    convex = extract_outline(P, hull='convex')
    area = shapely.Polygon(V).area
    assert abs(shapely.Polygon(concave.vertices).area / area - 1) < 0.04
    hull_area = shapely.Polygon(V).convex_hull.area
    assert abs(shapely.Polygon(convex.vertices).area / hull_area - 1) < 0.04
    assert concave.hull == 'concave' and convex.hull == 'convex'


def test_holes_are_ignored():
    outer = shapely.box(0, 0, 0.1, 0.1)
    ring = outer.difference(shapely.box(0.03, 0.03, 0.07, 0.07))
    rng = np.random.default_rng(0)
    Q = rng.uniform(0, 0.1, (30_000, 2))
    Q = Q[shapely.contains_xy(ring, Q[:, 0], Q[:, 1])]
    o = extract_outline(np.column_stack([Q, np.full(len(Q), 0.02)]), plane=[0, 0, 1, 0])
    poly = shapely.Polygon(o.vertices)
    assert not list(poly.interiors)
    assert abs(poly.area / outer.area - 1) < 0.03


def test_two_dimensional_points_keep_their_coordinates():
    V = cl.PARTS['triangle'] + [5.0, -3.0]
    Q = cl.sample_polygon(np.random.default_rng(1), V, 5000)
    o = extract_outline(Q)
    assert cl.hausdorff(V, o.vertices) <= _bound(o, 0.0)
    with pytest.raises(OutlineError, match='in-plane already'):
        extract_outline(Q, plane=[0, 0, 1, 0])


def test_the_largest_cluster_is_the_object():
    big = cl.sample_polygon(np.random.default_rng(0), cl.PARTS['pentagon'], 6000)
    small = cl.sample_polygon(np.random.default_rng(1), 0.3 * cl.PARTS['triangle'] + 0.2, 1500)
    o = extract_outline(np.concatenate([big, small]))
    assert cl.hausdorff(cl.PARTS['pentagon'], o.vertices) <= _bound(o, 0.0)
    assert o.vertices.max() < 0.06 and o.counts['outliers'] > 0   # none near the triangle


def test_a_large_top_face_is_not_taken_for_the_table():
    # as many top-face points as table points: the table is the plane that surrounds the rest
    P = cl.top_face_cloud(cl.PARTS['hexagon_notch'], noise=0.002, table=True, seed=1)
    o = extract_outline(P)
    assert o.support[2] > 0.99 and abs(o.support[3]) < 0.005
    assert cl.hausdorff(cl.PARTS['hexagon_notch'], o.plane.points[:, :2]) <= _bound(o, 0.002)


def test_extraction_is_deterministic_for_a_seed():
    P = cl.top_face_cloud(cl.PARTS['l_shape'], noise=0.001, table=True, outliers=100, seed=4)
    assert extract_outline(P, seed=7) == extract_outline(P, seed=7)


def test_the_points_reaching_the_hull_are_capped():
    P = cl.top_face_cloud(cl.PARTS['pentagon'], n=200_000, noise=0.0005, seed=0)
    o = extract_outline(P, plane=[0, 0, 1, 0], max_points=5000)
    assert o.counts['object'] == 200_000 and o.counts['used'] <= 5000
    assert cl.hausdorff(cl.PARTS['pentagon'], o.plane.points[:, :2]) <= _bound(o, 0.0005)


def test_the_vertex_limit_coarsens_the_simplification():
    t = np.linspace(0, 2 * math.pi, 4000, endpoint=False)
    disc = np.column_stack([np.cos(t), np.sin(t)]) * np.sqrt(
        np.random.default_rng(0).uniform(0, 1, (4000, 1)))
    o = extract_outline(disc, max_vertices=8)
    assert len(o.vertices) <= 8 and any('instead of' in note for note in o.notes)


def test_the_input_cap_refuses_huge_clouds(monkeypatch):
    monkeypatch.setattr(extract_module, 'MAX_INPUT_POINTS', 100)
    with pytest.raises(OutlineError, match='more than the limit of 100'):
        extract_outline(np.zeros((101, 3)))


@pytest.mark.parametrize('points, kwargs, match', [
    (np.zeros((2, 3)), {}, 'at least 3 finite points'),
    (np.full((50, 3), np.nan), {}, 'at least 3 finite points'),
    (np.zeros((10, 3)), {}, 'all points coincide'),
    (np.random.default_rng(0).uniform(0, 1, (100, 3)), {'plane': [0, 0, 0, 1]}, 'no normal'),
    (np.random.default_rng(0).uniform(0, 1, (100, 3)), {'plane': [0, 0, 1]}, 'four'),
    (np.random.default_rng(0).uniform(0, 1, (100, 3)), {'hull': 'alpha'}, 'hull must be'),
    (np.random.default_rng(0).uniform(0, 1, (100, 3)), {'noise': -1.0}, 'noise must be'),
    (np.random.default_rng(0).uniform(0, 1, (100, 3)), {'ratio': 2.0}, 'ratio must be'),
    ([[0, 0, 'x']] * 5, {}, 'points must be'),
])
def test_bad_inputs_raise_outline_errors(points, kwargs, match):
    with pytest.raises(OutlineError, match=match):
        extract_outline(points, **kwargs)


def test_a_table_alone_has_no_object():
    g = np.random.default_rng(0).uniform(0, 1, (2000, 2))
    with pytest.raises(OutlineError, match='no object above the support plane'):
        extract_outline(np.column_stack([g, np.zeros(len(g))]))


def test_ransac_finds_a_tilted_plane_among_outliers():
    rng = np.random.default_rng(0)
    g = rng.uniform(-1, 1, (3000, 2))
    n = np.array([0.3, -0.2, 1.0]) / np.linalg.norm([0.3, -0.2, 1.0])
    P = np.column_stack([g, -(0.3 * g[:, 0] - 0.2 * g[:, 1] + 0.5)]) / np.array([1, 1, 1.0])
    P = np.concatenate([P, rng.uniform(-1, 1, (2000, 3))])
    fit = fit_support_plane(P, threshold=0.01, seed=1)
    assert abs(abs(fit.normal @ n) - 1) < 1e-9
    assert fit.inliers[:3000].all()


# --- grasps planned on outlines, evaluated on the true parts ----------------------

MARGINS = {'triangle': 0.05, 'pentagon': 0.05, 'hexagon_notch': 0.25}


@pytest.mark.parametrize('name', sorted(MARGINS))
@pytest.mark.parametrize('noise', NOISES)
@pytest.mark.parametrize('seed', [0, 1, 2])
def test_planned_contacts_hold_on_the_true_part(name, noise, seed):
    V = cl.PARTS[name]
    P = cl.top_face_cloud(V, noise=noise, table=True, outliers=50, holes=1, seed=seed)
    o = extract_outline(P)
    W = o.plane.points[:, :2]         # the part's frame (identity pose)
    g = plan(W).best
    assert g.feasible
    ring = shapely.Polygon(V).exterior
    dH = cl.hausdorff(V, W)
    assert dH <= _bound(o, noise)
    assert shapely.distance(shapely.points(g.contacts), ring).max() <= dH + 1e-12
    at = plan(V, PlanOptions(center=g.center)).best
    assert at.feasible
    assert abs(at.rho_con - g.rho_con) <= MARGINS[name]


@pytest.mark.parametrize('name, V', [
    ('rectangle', np.array([[0, 0], [0.1, 0], [0.1, 0.05], [0, 0.05]])),
    ('l_shape', cl.L_SHAPE),
])
def test_the_optimum_can_jump_with_noise(name, V):
    # No three-finger grasp on the true part (axis-parallel normals only), yet the noisy
    # outline has short edges at its rounded corners whose normals give one: a planned grasp
    # of an outline is not a grasp of the part. What holds is the distance of its contacts.
    assert not plan(V).best.feasible
    P = cl.top_face_cloud(V, noise=0.001, table=True, seed=0)
    o = extract_outline(P)
    g = plan(o.plane.points[:, :2]).best
    assert g.feasible
    assert not plan(V, PlanOptions(center=g.center)).best.feasible
    ring = shapely.Polygon(V).exterior
    assert shapely.distance(shapely.points(g.contacts), ring).max() <= _bound(o, 0.001)


# --- concave parts, strays, scale ------------------------------------------------


@pytest.mark.parametrize('name', sorted(cl.CONCAVE))
@pytest.mark.parametrize('noise', NOISES)
def test_concave_parts_are_within_the_stated_bound(name, noise):
    # a notch 12 mm wide, a U, a V notch (53 degrees) and a C: the alpha shape follows them
    V = cl.CONCAVE[name]
    for seed in (0, 1):
        P = cl.top_face_cloud(V, noise=noise, table=True, outliers=50, holes=1, seed=seed)
        o = extract_outline(P)
        assert o.hull == 'concave'
        assert cl.hausdorff(V, o.plane.points[:, :2]) <= _bound(o, noise)
        # the area within a band of 1 mm per mm of noise (plus 5 %) around the boundary
        assert abs(shapely.Polygon(o.vertices).area / shapely.Polygon(V).area - 1) \
            < 0.05 + 40 * noise


@pytest.mark.parametrize('where', [(10.0, 3.0, 5.0), (0.05, 0.04, 10.0), (-1e6, 0.0, 0.0),
                                   (0.05, 0.04, -3.0)])
@pytest.mark.parametrize('table', [False, True])
def test_a_few_far_strays_decide_nothing(where, table):
    V = cl.PARTS['pentagon']
    P = cl.top_face_cloud(V, noise=0.001, table=table, outliers=20, seed=2)
    clean = extract_outline(P) if table else extract_outline(P, plane=[0, 0, 1, 0])
    strays = np.array([where, np.add(where, 0.001), np.multiply(where, 1.5)])
    Q = np.concatenate([P, strays])
    o = extract_outline(Q) if table else extract_outline(Q, plane=[0, 0, 1, 0])
    assert o.counts['strays'] == 3
    assert cl.hausdorff(V, o.plane.points[:, :2]) <= _bound(o, 0.001)
    assert cl.hausdorff(clean.plane.points[:, :2], o.plane.points[:, :2]) <= 2 * _bound(o, 0)


@pytest.mark.parametrize('scale', [1e-140, 1e-60, 1e-6, 1e6, 1e60, 1e140])
def test_the_outline_is_the_same_at_every_scale_and_warns_nothing(scale, recwarn):
    V = cl.PARTS['triangle']
    P = cl.top_face_cloud(V, noise=0.0005, table=True, outliers=20, seed=1)
    ref = extract_outline(P)
    o = extract_outline(P * scale)
    assert not [w for w in recwarn if issubclass(w.category, RuntimeWarning)]
    assert len(o.vertices) == len(ref.vertices)
    assert np.allclose(o.vertices / scale, ref.vertices, rtol=1e-9, atol=1e-12)
    assert np.isclose(o.noise / scale, ref.noise) and np.isclose(o.spacing / scale, ref.spacing)
    assert np.allclose(o.support[:3], ref.support[:3])


@pytest.mark.parametrize('points, match', [
    (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1e200, 0, 0]]), 'beyond the exact range'),
    (np.array([[1e9, 0, 0], [1e9 + 1e-5, 0, 0], [1e9, 1e-5, 0], [1e9, 0, 1e-5]] * 4),
     'too small'),
])
def test_coordinates_out_of_range_are_refused(points, match):
    with pytest.raises(OutlineError, match=match):
        extract_outline(points)


def test_outline_errors_are_grasp3_errors():
    assert issubclass(OutlineError, Grasp3Error)
