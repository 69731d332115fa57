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
DXF drawings into ``grasp3 plan``: geometry, frames and layers, bounds, units, curves held.

Every drawing is written here with ezdxf, as a CAD user draws it: lines and arcs, bulged
polylines, splines, ellipses and block references; sheet frames with title blocks, inner
borders and layers of their own, hidden layers, several parts; huge and self-crossing
entities; every ``$INSUNITS`` unit. The outline is checked against the drawn geometry (within
the chord), and grasps on curves against the true curves.
"""

from __future__ import annotations

import argparse
import json
import math

from cli_support import assert_one_error_line
from grasp3_cli.formats import read_part
from grasp3_cli.formats.dxf import _walk
from grasp3_cli.formats.dxf import DEFAULT_CHORD, INSUNITS, read_dxf
from grasp3_cli.formats.dxf.curves import Arc, EllipseArc, Spline
from grasp3_core.geometry.metrics import alpha_max_of_angles, rho_con_of_alpha
import numpy as np
import pytest
import shapely

ezdxf = pytest.importorskip('ezdxf')

MM = 1e-3
#: A hexagon with a notch [mm]: the part inside most drawings here.
PART = [(100, 100), (180, 90), (210, 150), (170, 200), (140, 160), (100, 190), (70, 140)]


def _args(**kw):
    base = {'pixel_size': None, 'units': None, 'chord': DEFAULT_CHORD, 'plane': None,
            'noise': None, 'hull': 'concave', 'layer': None, 'loop': None}
    base.update(kw)
    return argparse.Namespace(**base)


def _doc(units=4):
    doc = ezdxf.new()
    doc.header['$INSUNITS'] = units
    return doc


def _rect(msp, x0, y0, x1, y1, **attribs):
    return msp.add_lwpolyline([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], close=True,
                              dxfattribs=attribs)


def _title_block(msp, x1, y0, **attribs):
    """Draw a title block in the lower-right corner of a frame ending at x1, y0: cells, text."""
    _rect(msp, x1 - 180, y0, x1, y0 + 56, **attribs)
    for y in (y0 + 14, y0 + 28, y0 + 42):
        msp.add_line((x1 - 180, y), (x1, y), dxfattribs=attribs)
    msp.add_line((x1 - 90, y0), (x1 - 90, y0 + 56), dxfattribs=attribs)
    msp.add_text('PART 4711', dxfattribs={'insert': (x1 - 170, y0 + 44), 'height': 5, **attribs})


def _hausdorff_mm(V, polygon_mm):
    truth = shapely.Polygon(np.asarray(polygon_mm, dtype=float) * MM)
    return shapely.hausdorff_distance(shapely.Polygon(V).exterior, truth.exterior)


def _save(doc, tmp_path, name):
    path = tmp_path / name
    doc.saveas(path)
    return str(path)


# --- geometry (lines, arcs, bulges, splines, blocks) ------------------------------


def _rounded_rectangle(msp, w, h, r, at=(0.0, 0.0)):
    """Lines and quarter arcs (a slot with rounded corners), mm."""
    x0, y0 = at
    msp.add_line((x0 + r, y0), (x0 + w - r, y0))
    msp.add_line((x0 + w, y0 + r), (x0 + w, y0 + h - r))
    msp.add_line((x0 + w - r, y0 + h), (x0 + r, y0 + h))
    msp.add_line((x0, y0 + h - r), (x0, y0 + r))
    for (cx, cy), a in (((w - r, r), 270), ((w - r, h - r), 0), ((r, h - r), 90), ((r, r), 180)):
        msp.add_arc((x0 + cx, y0 + cy), r, a, a + 90)


def test_dxf_lines_and_arcs_in_millimetres(tmp_path):
    doc = _doc(units=4)
    _rounded_rectangle(doc.modelspace(), 80.0, 40.0, 10.0)
    part = read_part(_save(doc, tmp_path, 'slot.dxf'), _args(chord=1e-5))
    truth = shapely.box(0.01, 0.01, 0.07, 0.03).buffer(0.01, quad_segs=256)
    got = shapely.Polygon(part.vertices)
    # inscribed chords: within the chord of the arcs, exact on the lines
    assert shapely.hausdorff_distance(got.exterior, truth.exterior, densify=0.01) <= 1e-5 + 1e-9
    assert got.exterior.is_ccw and part.notes == []


def test_dxf_bulged_polyline_spline_and_block_reference(tmp_path):
    doc = _doc(units=6)      # metres
    # a D shape: a bulge of 1 on the closing segment is a half circle
    doc.modelspace().add_lwpolyline([(0, 0, 0, 0, 0), (0.1, 0, 0, 0, 1.0)], format='xyseb',
                                    close=True)
    part = read_part(_save(doc, tmp_path, 'd.dxf'), _args())
    # inscribed chords within 0.1 mm of the arc: the area is short by less than chord x arc
    deficit = math.pi * 0.05 ** 2 / 2 - shapely.Polygon(part.vertices).area
    assert 0 < deficit < 1e-4 * math.pi * 0.05
    # a spline through a circle's points, back to the first, in a block inserted rotated, scaled
    doc = _doc(units=4)
    block = doc.blocks.new('PART')
    t = np.linspace(0, 2 * math.pi, 13)[:-1]
    ring = [(10 * math.cos(a), 10 * math.sin(a)) for a in t]
    block.add_spline(ring + ring[:1])
    doc.modelspace().add_blockref('PART', (100, 50), dxfattribs={'xscale': 2.0, 'yscale': 2.0,
                                                                 'rotation': 30})
    V = read_part(_save(doc, tmp_path, 'b.dxf'), _args()).vertices
    centre = V.mean(axis=0)
    assert np.allclose(centre, [0.1, 0.05], atol=1e-3)
    assert np.allclose(np.hypot(*(V - centre).T), 0.02, atol=1.5e-3)


@pytest.mark.parametrize('mirror', [False, True])
def test_mirrored_blocks_and_negative_extrusions_keep_the_geometry(tmp_path, mirror):
    doc = _doc()
    block = doc.blocks.new('SLOT')
    _rounded_rectangle(block, 60.0, 30.0, 8.0)
    block.add_lwpolyline([(0, 0)], dxfattribs={'layer': 'X'})     # a stray vertex: no piece
    doc.modelspace().add_blockref('SLOT', (200, 100), dxfattribs={
        'xscale': -1.0 if mirror else 1.0})
    V = read_part(_save(doc, tmp_path, 'm.dxf'), _args()).vertices
    x0 = 200 - 60 if mirror else 200
    truth = shapely.box(x0 + 8, 108, x0 + 52, 122).buffer(8, quad_segs=256)
    got = shapely.Polygon(V / MM)
    assert shapely.hausdorff_distance(got.exterior, truth.exterior, densify=0.01) <= 0.1001


# --- which loop is the part: frames, title blocks, layers ------------------------


def test_a_frame_with_a_title_block_is_not_the_part(tmp_path):
    doc = _doc()
    msp = doc.modelspace()
    _rect(msp, 0, 0, 420, 297)            # A3 sheet frame, same layer as the part
    _title_block(msp, 420, 0)
    msp.add_lwpolyline(PART, close=True)
    msp.add_circle((140, 140), 10)         # a hole of the part
    part = read_part(_save(doc, tmp_path, 'a3.dxf'), _args())
    assert _hausdorff_mm(part.vertices, PART) <= 1e-12
    assert any('a frame with a title block: not the part' in n for n in part.notes)


def test_a_frame_on_a_layer_of_its_own_is_not_the_part(tmp_path):
    doc = _doc()
    doc.layers.add('BORDER')
    msp = doc.modelspace()
    _rect(msp, 0, 0, 297, 210, layer='BORDER')
    msp.add_lwpolyline(PART, close=True)
    part = read_part(_save(doc, tmp_path, 'a4.dxf'), _args())
    assert _hausdorff_mm(part.vertices, PART) <= 1e-12
    assert any('a frame on layer BORDER' in n for n in part.notes)


def test_a_double_border_with_a_title_block_is_peeled(tmp_path):
    doc = _doc()
    msp = doc.modelspace()
    _rect(msp, 0, 0, 420, 297)
    _rect(msp, 20, 10, 410, 287)          # the drawing border inside the sheet edge
    _title_block(msp, 410, 10)
    msp.add_lwpolyline(PART, close=True)
    part = read_part(_save(doc, tmp_path, 'two.dxf'), _args())
    assert _hausdorff_mm(part.vertices, PART) <= 1e-12
    assert sum('not the part' in n for n in part.notes) == 2


@pytest.mark.parametrize('state', ['off', 'freeze'])
def test_off_and_frozen_layers_are_ignored(tmp_path, state):
    doc = _doc()
    frame = doc.layers.add('FRAME')
    getattr(frame, state)()
    msp = doc.modelspace()
    _rect(msp, 0, 0, 420, 297, layer='FRAME')
    _title_block(msp, 420, 0, layer='FRAME')
    msp.add_lwpolyline(PART, close=True)
    part = read_part(_save(doc, tmp_path, 'hidden.dxf'), _args())
    assert _hausdorff_mm(part.vertices, PART) <= 1e-12
    assert any('hidden layers ignored (FRAME' in n for n in part.notes)


def test_a_title_block_in_a_frozen_block_reference_is_hidden(tmp_path):
    doc = _doc()
    doc.layers.add('TB').freeze()
    block = doc.blocks.new('TITLE')
    _rect(block, 0, 0, 420, 297)
    _title_block(block, 420, 0)
    msp = doc.modelspace()
    msp.add_blockref('TITLE', (0, 0), dxfattribs={'layer': 'TB'})
    msp.add_lwpolyline(PART, close=True)
    part = read_part(_save(doc, tmp_path, 'tb.dxf'), _args())
    assert _hausdorff_mm(part.vertices, PART) <= 1e-12


def test_a_rectangular_plate_with_holes_is_the_part_and_says_so(tmp_path):
    doc = _doc()
    msp = doc.modelspace()
    _rect(msp, 0, 0, 60, 40)
    msp.add_circle((15, 20), 5)
    msp.add_circle((45, 20), 5)
    part = read_part(_save(doc, tmp_path, 'plate.dxf'), _args())
    assert abs(shapely.Polygon(part.vertices).area - 0.06 * 0.04) < 1e-12
    assert any('read as a plate with holes' in n for n in part.notes)


def test_several_parts_are_refused_in_one_line_and_loop_picks_one(tmp_path, cli_in):
    doc = _doc()
    msp = doc.modelspace()
    _rect(msp, 0, 0, 420, 297)
    _title_block(msp, 420, 0)
    msp.add_lwpolyline(PART, close=True)
    msp.add_lwpolyline([(250, 100), (300, 100), (275, 160)], close=True)
    path = _save(doc, tmp_path, 'two.dxf')
    status, out, err = cli_in(['plan', path])
    assert_one_error_line(status, out, err, 'two.dxf', '2 separate closed loops could be the '
                          'part', '#1 0.14 x 0.11 m', '#2 0.05 x 0.06 m', '--loop N')
    assert len(err.strip()) - len(str(tmp_path)) <= 200
    part = read_part(path, _args(loop=2))
    assert _hausdorff_mm(part.vertices, [(250, 100), (300, 100), (275, 160)]) <= 1e-12
    frame = read_part(path, _args(loop=3))         # the frame, listed after the candidates
    assert abs(shapely.Polygon(frame.vertices).area - 0.42 * 0.297) < 1e-9
    assert_one_error_line(*cli_in(['plan', path, '--loop', '9']), '--loop 9', '1 to 3')


def test_layer_selects_and_names_what_is_there(tmp_path, cli_in):
    doc = _doc()
    doc.layers.add('PART')
    doc.layers.add('CLUTTER').off()
    msp = doc.modelspace()
    msp.add_lwpolyline(PART, close=True, dxfattribs={'layer': 'PART'})
    msp.add_lwpolyline([(250, 100), (300, 100), (275, 160)], close=True)
    _rect(msp, 300, 0, 400, 50, layer='CLUTTER')
    path = _save(doc, tmp_path, 'layers.dxf')
    part = read_part(path, _args(layer=['part']))          # case-insensitive, as DXF is
    assert _hausdorff_mm(part.vertices, PART) <= 1e-12
    off = read_part(path, _args(layer=['CLUTTER']))        # named: read although it is off
    assert abs(shapely.Polygon(off.vertices).area - 0.1 * 0.05) < 1e-12
    assert_one_error_line(*cli_in(['plan', path, '--layer', 'NOPE']), 'no curves on layer nope',
                          'layers with curves: 0, CLUTTER, PART')


# --- self-crossing, bounds, units ---------------------------------------------------


@pytest.mark.parametrize('draw, fragment', [
    (lambda m: m.add_lwpolyline([(0, 0), (10, 10), (10, 0), (0, 10)], close=True),
     'LWPOLYLINE'),
    (lambda m: [m.add_line(*s) for s in (((0, 0), (10, 10)), ((10, 10), (10, 0)),
                                         ((10, 0), (0, 10)), ((0, 10), (0, 0)))],
     'crosses or touches itself at (0.005, 0.005)'),
    (lambda m: m.add_spline([(0, 0), (20, 20), (20, 0), (0, 20), (0, 0)]), 'SPLINE'),
])
def test_a_self_crossing_outline_is_an_error(tmp_path, cli_in, draw, fragment):
    doc = _doc()
    draw(doc.modelspace())
    path = _save(doc, tmp_path, 'cross.dxf')
    assert_one_error_line(*cli_in(['plan', path]), 'cross.dxf', fragment, 'cross')


def test_huge_entities_and_drawings_are_refused_at_once(tmp_path, cli_in, monkeypatch):
    doc = _doc()
    doc.modelspace().add_circle((0, 0), 1e200)
    assert_one_error_line(*cli_in(['plan', _save(doc, tmp_path, 'huge.dxf')]), 'huge.dxf',
                          'CIRCLE', 'chords at --chord 0.0001 m', 'limit of 100000 per entity')
    doc = _doc()
    for k in range(12):        # each under the entity limit, together over the drawing's
        doc.modelspace().add_circle((0, 2e8 * k), 5e7)     # 50,000 chords each
    monkeypatch.setattr(_walk, 'MAX_DRAWING_VERTICES', 200_000)
    assert_one_error_line(*cli_in(['plan', _save(doc, tmp_path, 'many.dxf')]), 'many.dxf',
                          'more than 200000 chords')
    doc = _doc()
    block = doc.blocks.new('B')
    block.add_line((0, 0), (1, 0))
    doc.modelspace().add_blockref('B', (0, 0), dxfattribs={
        'row_count': 2000, 'column_count': 2000, 'row_spacing': 2, 'column_spacing': 2})
    monkeypatch.setattr(_walk, 'MAX_ENTITIES', 2000)
    assert_one_error_line(*cli_in(['plan', _save(doc, tmp_path, 'array.dxf')]), 'array.dxf',
                          'more than 2000 entities')


@pytest.mark.parametrize('code', sorted(INSUNITS))
def test_every_insunits_length_unit(tmp_path, code):
    doc = _doc(units=code)
    doc.modelspace().add_lwpolyline([(0, 0), (4, 0), (0, 3)], close=True)
    metres = INSUNITS[code][1]
    part = read_part(_save(doc, tmp_path, 'u.dxf'), _args(chord=0.01 * metres))
    assert np.allclose(np.sort(part.vertices, axis=0),
                       np.sort(np.array([[0, 0], [4, 0], [0, 3]]) * metres, axis=0),
                       rtol=1e-12, atol=0)


def test_dxf_units(tmp_path, cli_in):
    doc = _doc(units=0)
    doc.modelspace().add_lwpolyline([(0, 0), (4, 0), (2, 3)], close=True)
    path = _save(doc, tmp_path, 'unitless.dxf')
    assert_one_error_line(*cli_in(['plan', path]), 'unitless.dxf', 'no length unit', '--units')
    status, out, err = cli_in(['plan', path, '--units', 'in', '--json'])
    assert status == 0, err
    assert np.asarray(json.loads(out)['contacts']).max() <= 4 * 0.0254 + 1e-12
    status, out, err = cli_in(['plan', path, '--units', 'km', '--json'])
    assert status == 0 and np.asarray(json.loads(out)['contacts']).max() > 1000


def test_dxf_errors(tmp_path, cli_in):
    doc = _doc()
    doc.modelspace().add_line((0, 0), (10, 0))
    doc.modelspace().add_line((10, 0), (10, 10))
    assert_one_error_line(*cli_in(['plan', _save(doc, tmp_path, 'open.dxf')]), 'open.dxf',
                          'no closed outline')
    assert_one_error_line(*cli_in(['plan', _save(_doc(), tmp_path, 'blank.dxf')]),
                          'blank.dxf', 'no visible lines, arcs')
    (tmp_path / 'junk.dxf').write_text('this is not a drawing')
    assert_one_error_line(*cli_in(['plan', str(tmp_path / 'junk.dxf')]), 'junk.dxf',
                          'not a readable DXF drawing')


# --- curves flattened within the chord, grasps held on the true curves --------------


def _random_curves(rng):
    """Arcs, ellipses and (rational) splines of sizes 1 mm to 1 m, in metres."""
    for _ in range(6):
        r = 10 ** rng.uniform(-3, 0)
        a0 = rng.uniform(-4, 4)
        yield Arc(kind='ARC', handle='', layer='0', t0=a0, t1=a0 + rng.uniform(0.01, 2 * math.pi),
                  centre=tuple(rng.uniform(-1, 1, 2)), radius=r)
        a, ratio, phi = 10 ** rng.uniform(-3, 0), rng.uniform(0.05, 1), rng.uniform(0, 6)
        major = a * np.array([math.cos(phi), math.sin(phi)])
        minor = ratio * a * np.array([-math.sin(phi), math.cos(phi)]) * rng.choice([-1, 1])
        yield EllipseArc(kind='ELLIPSE', handle='', layer='0', t0=0.3, t1=0.3 + 2 * math.pi,
                         centre=(0.0, 0.0), major=tuple(major), minor=tuple(minor))
        n, p = int(rng.integers(4, 12)), int(rng.integers(1, 4))
        knots = np.concatenate([[0] * p, np.sort(rng.uniform(0, 1, n - p + 1)), [1] * p])
        knots[p], knots[n] = 0, 1
        yield Spline(kind='SPLINE', handle='', layer='0', t0=0.0, t1=1.0, degree=p,
                     knots=tuple(knots),
                     control=tuple(map(tuple, rng.uniform(-0.05, 0.05, (n, 2)))),
                     weights=tuple(rng.uniform(0.2, 3, n)))


@pytest.mark.parametrize('seed', range(4))
def test_every_chord_is_within_the_tolerance_of_its_curve(seed):
    # the bound is proven (sagitta, |P''| bounds); checked on 256 points of every chord
    rng = np.random.default_rng(seed)
    for curve in _random_curves(rng):
        chord = 10 ** rng.uniform(-5, -3)
        t = curve.params(chord)
        assert len(t) - 1 == curve.chords(chord)
        P = curve.points(t)
        s = t[:-1, None] + np.linspace(0, 1, 256)[None, :] * np.diff(t)[:, None]
        Q = curve.points(s.ravel()).reshape(len(t) - 1, 256, 2)
        a, b = P[:-1, None, :], P[1:, None, :]
        d = b - a
        u = np.clip(np.sum((Q - a) * d, axis=2) / np.maximum(np.sum(d * d, axis=2), 1e-300),
                    0, 1)
        gap = np.hypot(*np.moveaxis(Q - (a + u[..., None] * d), 2, 0))
        assert gap.max() <= chord * (1 + 1e-9)


def _true_normal_check(grasp, exact):
    """Contacts on the exact curves, normals theirs, meeting at the centre; return rho_con."""
    c = np.asarray(grasp['center'])
    angles = []
    for p, n in zip(np.asarray(grasp['contacts']), np.asarray(grasp['normals'])):
        gap, normal = exact(p)
        assert gap <= 1e-12                       # on the true boundary
        assert abs(abs(n @ normal) - 1) <= 1e-9   # its true normal
        assert abs(n[0] * (c - p)[1] - n[1] * (c - p)[0]) <= 1e-12    # the line through c
        angles.append(math.atan2(n[1], n[0]))
    return float(rho_con_of_alpha(alpha_max_of_angles(*angles)))


def _ellipse_exact(a, b):
    def exact(p):
        x, y = p
        gap = abs(math.hypot(x / a, y / b) - 1) * min(a, b)
        g = np.array([x / a ** 2, y / b ** 2])
        return gap, g / np.hypot(*g)
    return exact


@pytest.mark.parametrize('a, b', [(50, 30), (60, 20), (40, 38)])
def test_a_grasp_on_an_ellipse_holds_on_the_true_ellipse(tmp_path, cli, a, b):
    doc = _doc()
    doc.modelspace().add_ellipse((0, 0), major_axis=(a, 0), ratio=b / a)
    status, out, err = cli(['plan', _save(doc, tmp_path, 'e.dxf'), '--json'])
    assert status == 0, err
    d = json.loads(out)
    curves = d['source']['curves']
    assert curves['curves'][0]['kind'] == 'ELLIPSE'
    assert curves['curves'][0]['edges'] == [[0, d['n_vertices'] - 1]]
    assert d['feasible'] and curves['grasp']['placed'] and curves['grasp']['holds']
    rho = _true_normal_check(d, _ellipse_exact(a * MM, b * MM))
    assert rho == pytest.approx(d['rho_con'], abs=1e-12) and rho > 0
    assert d['tolerance'] == 0.0


def test_a_disc_is_grasped_at_its_centre_with_rho_one_half(tmp_path, cli):
    doc = _doc()
    doc.modelspace().add_circle((10, 20), 30)
    status, out, err = cli(['plan', _save(doc, tmp_path, 'disc.dxf'), '--json'])
    d = json.loads(out)
    assert status == 0 and d['feasible']
    assert np.allclose(d['center'], [0.01, 0.02], atol=1e-15)

    def exact(p):
        r = np.asarray(p) - [0.01, 0.02]
        return abs(np.hypot(*r) - 0.03), -r / np.hypot(*r)
    assert _true_normal_check(d, exact) == pytest.approx(0.5, abs=1e-9)


def test_a_slot_finds_its_true_optimum_on_the_arcs(tmp_path, cli_in):
    # a stadium (two lines, two half circles): the true optimum 1/2 has two fingers on the
    # arcs, whose chords alone give less
    doc = _doc()
    msp = doc.modelspace()
    msp.add_line((10, 0), (70, 0))
    msp.add_line((70, 40), (10, 40))
    msp.add_arc((70, 20), 20, -90, 90)
    msp.add_arc((10, 20), 20, 90, 270)
    status, out, err = cli_in(['plan', _save(doc, tmp_path, 'slot.dxf'), '--json'])
    d = json.loads(out)
    assert status == 0 and d['feasible']
    assert d['source']['curves']['grasp']['outline_rho_con'] < 0.49
    kinds = sorted(c['kind'] for c in d['source']['curves']['curves'])
    assert kinds == ['ARC', 'ARC']

    def exact(p):
        x, y = np.asarray(p) / MM
        if 10 < x < 70:
            return min(abs(y), abs(y - 40)) * MM, np.array([0.0, 1.0])
        o = np.array([70.0 if x >= 70 else 10.0, 20.0])
        r = np.array([x, y]) - o
        return abs(np.hypot(*r) - 20) * MM, r / np.hypot(*r)
    assert _true_normal_check(d, exact) == pytest.approx(0.5, abs=1e-9)


def test_curve_edges_are_chords_of_their_curves_and_line_edges_lie_on_the_lines(tmp_path):
    doc = _doc()
    _rounded_rectangle(doc.modelspace(), 80.0, 40.0, 10.0)
    drawing = read_dxf(_save(doc, tmp_path, 'rr.dxf'))
    V = drawing.vertices
    for e, c in enumerate(drawing.edge_curves):
        p, q = V[e], V[(e + 1) % len(V)]
        if c < 0:      # on one of the four lines
            on = [abs(p[1] - q[1]) < 1e-15 and abs(p[1] - y) < 1e-15 for y in (0, 0.04)] + \
                [abs(p[0] - q[0]) < 1e-15 and abs(p[0] - x) < 1e-15 for x in (0, 0.08)]
            assert any(on)
            continue
        arc = drawing.curves[c]
        for v in (p, q):
            assert abs(np.hypot(*(v - arc.centre)) - arc.radius) <= 1e-15
        mid = 0.5 * (p + q)
        assert arc.radius - np.hypot(*(mid - arc.centre)) <= DEFAULT_CHORD
