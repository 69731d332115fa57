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

"""``grasp3 catalogue build`` and ``grasp3 locate``: files in, the contract out, errors."""

import json
import math

from cli_support import assert_one_error_line, write
from grasp3_cli.catalogue import load_catalogue
from grasp3_core import Catalogue, PlanOptions
from grasp3_core.catalogue import Pose
import numpy as np
import parts
import pytest


@pytest.fixture(scope='module')
def folder(tmp_path_factory):
    """Write a folder of models: a mirror pair, a near-duplicate pair, a square (JSON)."""
    tmp = tmp_path_factory.mktemp('models')
    rng = np.random.default_rng(21)
    plate = parts.plate(rng)
    models = {'bracket': plate, 'bracket_mirror': parts.mirror(plate),
              'tab': parts.plate(rng), 'square': parts.SYMMETRIC['D4'][0]}
    models['tab_notched'] = parts.add_notch(models['tab'], rng, 0.005, 0.005)
    for name, V in models.items():
        (tmp / f'{name}.json').write_text(json.dumps({'vertices': V.tolist()}))
    return tmp, models


@pytest.fixture(scope='module')
def built(folder):
    """Build the catalogue of ``folder`` with the command (two jobs); return its path."""
    from grasp3_cli.main import main
    tmp, models = folder
    out = tmp / 'catalogue.json'
    assert main(['catalogue', 'build', str(tmp), '--output', str(out), '--hands',
                 'three-finger,parallel', '--top', '2', '--jobs', '2', '--no-progress']) == 0
    return out, models


def _observation(tmp_path, V, pose, name='seen.json'):
    seen = parts.move(V, pose.x, pose.y, pose.theta, pose.flipped)
    return write(tmp_path, name, {'vertices': seen.tolist()})


def test_build_writes_a_catalogue_the_core_reads(built):
    path, models = built
    data = json.loads(path.read_text())
    assert data['format'] == 'grasp3-catalogue' and data['version'] == 1
    assert sorted(m['id'] for m in data['models']) == sorted(models)
    assert set(data['hands']) == {'three-finger', 'parallel'}
    cat = Catalogue.from_dict(data)
    for name, V in models.items():
        assert np.array_equal(cat[name].vertices, V)
        assert cat[name].plans['three-finger']['grasps'] is not None
    assert len(cat['square'].symmetry) == 4
    assert (path.stat().st_mode & 0o777) != 0o600        # not mkstemp's private mode


def test_locate_json_is_the_contract_and_the_core_answer(cli, built, tmp_path):
    path, models = built
    pose = Pose(0.25, -0.1, 2.0)
    obs = _observation(tmp_path, models['tab_notched'], pose)
    status, out, err = cli(['locate', str(path), obs, '--json'])
    assert status == 0, err
    d = json.loads(out)
    for key in ('part', 'score', 'pose', 'equivalent_poses', 'grasps', 'candidates'):
        assert key in d
    assert d['part'] == 'tab_notched'
    assert d['pose']['x'] == pytest.approx(pose.x, abs=1e-9)
    assert d['pose']['theta'] == pytest.approx(pose.theta, abs=1e-9)
    assert d['candidates'][0]['part'] == 'tab'
    core = load_catalogue(str(path)).locate(json.loads(open(obs).read())['vertices'])
    expected = json.loads(json.dumps(core.to_dict()))
    assert {k: d[k] for k in expected} == expected
    assert d['time_s'] > 0 and d['load_s'] > 0


def test_locate_text_and_plot(cli_in, built, tmp_path):
    path, models = built
    obs = _observation(tmp_path, models['square'], Pose(0.0, 0.0, 0.2))
    status, out, err = cli_in(['locate', str(path), obs, '--plot', str(tmp_path / 'loc.png')])
    assert status == 0, err
    assert 'part square' in out and '3 equivalent poses' in out
    assert 'three-finger' in out and 'parallel' in out
    assert (tmp_path / 'loc.png').stat().st_size > 1000


def test_a_turned_over_part_is_its_mirror_twin_and_an_unknown_part_is_null(
        cli_in, built, tmp_path):
    path, models = built
    obs = _observation(tmp_path, models['bracket'], Pose(0.1, 0.1, 0.4, True))
    d = json.loads(cli_in(['locate', str(path), obs, '--json'])[1])
    assert d['part'] == 'bracket_mirror' and d['pose']['flipped'] is False
    gear = write(tmp_path, 'gear.json', {'vertices': (parts.SYMMETRIC['D8'][0] * 3).tolist()})
    status, out, _ = cli_in(['locate', str(path), gear, '--json'])
    d = json.loads(out)
    assert status == 0 and d['part'] is None and d['pose'] is None and d['candidates']
    d = json.loads(cli_in(['locate', str(path), gear, '--json', '--plan'])[1])
    assert d['planned_on'] == 'observation'
    assert set(d['grasps']) == {'three-finger', 'parallel'}
    assert 'no model fits well enough' in cli_in(['locate', str(path), gear])[1]


def test_models_and_observations_in_other_formats(cli_in, tmp_path):
    ezdxf = pytest.importorskip('ezdxf')
    doc = ezdxf.new(units=4)                      # millimetres
    V = parts.SYMMETRIC['C3'][0] * 1000
    doc.modelspace().add_lwpolyline([tuple(p) for p in V], close=True)
    doc.saveas(tmp_path / 'pinwheel.dxf')
    write(tmp_path, 'tri.json', {'vertices': [[0, 0], [0.08, 0], [0.02, 0.05]]})
    out = str(tmp_path / 'cat.json')
    status, _, err = cli_in(['catalogue', 'build', str(tmp_path / 'pinwheel.dxf'),
                             str(tmp_path / 'tri.json'), '--output', out, '--jobs', '1',
                             '--no-progress'])
    assert status == 0, err
    assert 'C3 x1' in err
    # a 2-D point file: points inside the pinwheel, turned by 0.5 rad (metres)
    rng = np.random.default_rng(0)
    inside = parts.move(V / 1000, 0.0, 0.0, 0.5)
    import shapely
    poly = shapely.Polygon(inside)
    pts = rng.uniform(inside.min(0), inside.max(0), (40000, 2))
    pts = pts[shapely.contains_xy(poly, pts[:, 0], pts[:, 1])]
    np.savetxt(tmp_path / 'seen.csv', pts, delimiter=',')
    status, stdout, err = cli_in(['locate', out, str(tmp_path / 'seen.csv'), '--json'])
    d = json.loads(stdout)
    assert status == 0 and d['part'] == 'pinwheel', err
    assert 'outline' in d['source']
    # three-fold: one of the equivalent poses turns by 0.5 rad
    thetas = [d['pose']['theta']] + [p['theta'] for p in d['equivalent_poses']]
    assert min(abs(math.remainder(t - 0.5, 2 * math.pi)) for t in thetas) < 0.02


def test_build_and_locate_honour_the_dxf_layer_and_loop_options(cli_in, tmp_path):
    """--layer and --loop reach the DXF reader of both commands (their one home: formats)."""
    ezdxf = pytest.importorskip('ezdxf')
    tri, pin = [[0, 0], [80, 0], [20, 50]], parts.SYMMETRIC['C3'][0] * 1000
    doc = ezdxf.new(units=4)                      # millimetres
    doc.layers.add('PART')
    msp = doc.modelspace()
    msp.add_lwpolyline([tuple(p) for p in tri], close=True, dxfattribs={'layer': 'PART'})
    msp.add_lwpolyline([tuple(p + 300) for p in pin], close=True)
    doc.saveas(tmp_path / 'sheet.dxf')
    out = str(tmp_path / 'cat.json')
    build = ['catalogue', 'build', str(tmp_path / 'sheet.dxf'), '--output', out, '--jobs', '1',
             '--no-progress']
    status, _, err = cli_in(build)                # two loops: which one is the part?
    assert status == 2 and '--loop N' in err
    status, _, err = cli_in(build + ['--layer', 'PART'])
    assert status == 0, err
    model = load_catalogue(out)['sheet']
    assert np.allclose(sorted(model.vertices.tolist()), sorted((np.array(tri) / 1000).tolist()))
    # the observation: the same sheet; --loop picks the triangle (#2, the smaller loop)
    status, stdout, err = cli_in(['locate', out, str(tmp_path / 'sheet.dxf'), '--json',
                                  '--loop', '2'])
    assert status == 0 and json.loads(stdout)['part'] == 'sheet', err
    status, stdout, err = cli_in(['locate', out, str(tmp_path / 'sheet.dxf'), '--json',
                                  '--loop', '1'])
    assert status == 0 and json.loads(stdout)['part'] is None, err


def test_input_options_are_every_reader_option():
    import argparse
    from grasp3_cli.formats import add_input_arguments, INPUT_OPTIONS, input_options
    parser = argparse.ArgumentParser()
    add_input_arguments(parser)
    args = parser.parse_args(['--layer', 'A', '--loop', '2', '--units', 'mm'])
    assert set(INPUT_OPTIONS) == set(vars(args)) >= {'layer', 'loop', 'units', 'chord'}
    assert input_options(args)['layer'] == ['A'] and input_options(args)['loop'] == 2


def test_names_keep_going_and_atomic_writes(cli_in, tmp_path):
    write(tmp_path, 'a.json', {'vertices': [[0, 0], [1, 0], [0, 1]]})
    write(tmp_path, 'bowtie.json', {'vertices': [[0, 0], [1, 1], [1, 0], [0, 1]]})
    names = write(tmp_path, 'names.json', {str(tmp_path / 'a.json'): 'triangle-a'})
    out = tmp_path / 'c.json'
    args = ['catalogue', 'build', str(tmp_path / 'a.json'), str(tmp_path / 'bowtie.json'),
            '--output', str(out), '--names', names, '--jobs', '1', '--no-progress']
    assert_one_error_line(*cli_in(args), '1 of 2 models failed', 'nothing written',
                          'bowtie.json', 'edges 0 and 2')
    assert not out.exists()
    status, _, err = cli_in(args + ['--keep-going'])
    assert status == 0 and 'left out' in err and 'bowtie.json' in err
    assert [m['id'] for m in json.loads(out.read_text())['models']] == ['triangle-a']
    assert not list(tmp_path.glob('.catalogue-*'))


@pytest.mark.parametrize('args, fragments', [
    (['catalogue', 'build', 'M', '--output', 'c.json', '--hands', 'gear'], ['unknown hand']),
    (['catalogue', 'build', 'M', '--output', 'c.json', '--hands', 'fingers'], ['--spacing']),
    (['catalogue', 'build', 'M', '--output', 'c.json', '--mu', '0'], ['--mu', '> 0']),
    (['catalogue', 'build', 'M', '--output', 'nodir/c.json'], ['does not exist']),
    (['catalogue', 'build', 'missing.json', '--output', 'c.json', '--no-progress'],
     ['1 of 1 models failed', 'missing.json']),
    (['catalogue'], ['required']),
    (['locate', 'nothere.json', 'M'], ['nothere.json', 'no such file']),
    (['locate', 'M', 'M'], ['M', 'not a grasp3 catalogue']),
    (['locate', 'notjson', 'M'], ['notjson', 'not JSON']),
    (['locate', 'C', 'bowtie.json'], ['bowtie.json', 'edges 0 and 2']),
    (['locate', 'C', 'M', '--min-inliers', '2'], ['--min-inliers', 'between 0 and 1']),
])
def test_bad_input_is_one_error_line(cli_in, tmp_path, args, fragments):
    write(tmp_path, 'M', {'vertices': [[0, 0], [1, 0], [0, 1]]})
    write(tmp_path, 'notjson', 'not json {')
    write(tmp_path, 'bowtie.json', {'vertices': [[0, 0], [1, 1], [1, 0], [0, 1]]})
    write(tmp_path, 'C', Catalogue.build({'t': [[0, 0], [1, 0], [0, 1]]},
                                         {'three-finger': PlanOptions()}).to_dict())
    assert_one_error_line(*cli_in(args), *fragments)


def test_a_newer_catalogue_version_is_refused(cli_in, tmp_path):
    data = Catalogue.build({'t': [[0, 0], [1, 0], [0, 1]]}).to_dict()
    data['version'] = 99
    cat = write(tmp_path, 'new.json', data)
    tri = write(tmp_path, 'tri.json', {'vertices': [[0, 0], [1, 0], [0, 1]]})
    assert_one_error_line(*cli_in(['locate', cat, tri]), 'version 99', 'upgrade grasp3')


def test_build_on_a_local_dask_cluster_equals_local_workers(cli_in, folder, built, tmp_path):
    pytest.importorskip('dask.distributed')
    tmp, _ = folder
    out = tmp_path / 'dask.json'
    status, _, err = cli_in(['catalogue', 'build', str(tmp / 'bracket.json'),
                             str(tmp / 'square.json'), '--output', str(out), '--hands',
                             'three-finger,parallel', '--top', '2', '--dask', 'local',
                             '--jobs', '1', '--no-progress'])
    assert status == 0, err
    mine = {m['id']: m for m in json.loads(out.read_text())['models']}
    theirs = {m['id']: m for m in json.loads(built[0].read_text())['models']}
    for name in ('bracket', 'square'):
        assert mine[name]['plans'] == theirs[name]['plans']
        assert mine[name]['symmetry'] == theirs[name]['symmetry']


def test_parts_that_differ_only_by_a_hole_are_named_twins(cli_in, tmp_path):
    ezdxf = pytest.importorskip('ezdxf')
    plate = [(0, 0), (80, 0), (80, 50), (30, 50), (30, 35), (0, 35)]       # mm
    for name, hole in (('solid', False), ('drilled', True)):
        doc = ezdxf.new(units=4)
        doc.modelspace().add_lwpolyline(plate, close=True)
        if hole:
            doc.modelspace().add_circle((55, 20), 6)
        doc.saveas(tmp_path / f'{name}.dxf')
    out = str(tmp_path / 'c.json')
    status, _, err = cli_in(['catalogue', 'build', str(tmp_path / 'solid.dxf'),
                             str(tmp_path / 'drilled.dxf'), '--output', out, '--jobs', '1',
                             '--no-progress'])
    assert status == 0, err
    assert 'models solid and drilled have the same outline' in err
    seen = write(tmp_path, 'seen.json', {'vertices': (np.array(plate) / 1000).tolist()})
    d = json.loads(cli_in(['locate', out, seen, '--json'])[1])
    assert d['part'] in ('solid', 'drilled') and d['score']['margin'] < 1e-6
