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

"""Grasp plots: files of the requested format, clear errors for unwritable paths."""

from grasp3_cli.plot import check_plot_path, plot_grasp, PlotError
from grasp3_core import DEFAULT_PART, Grasp3Error, solve
import numpy as np
from polygons import many_parallel, random_simple, rectangle
import pytest

PNG_MAGIC = b'\x89PNG\r\n\x1a\n'


@pytest.mark.parametrize('name', ['grasp.png', 'GRASP.PNG', 'grasp.svg'])
def test_feasible_grasp_is_drawn_in_the_format_of_the_extension(tmp_path, name):
    path = tmp_path / name
    plot_grasp(solve(DEFAULT_PART), path)
    data = path.read_bytes()
    if name.lower().endswith('.png'):
        assert data[:8] == PNG_MAGIC and len(data) > 20000
    else:
        text = data.decode()
        assert '<svg' in text[:1000] and text.count('<path') > 20


def test_infeasible_result_is_drawn_with_its_title(tmp_path):
    path = tmp_path / 'rect.svg'
    plot_grasp(solve(rectangle(3, 1)), path)
    # matplotlib writes SVG text as glyph paths, but keeps the title in a comment
    assert 'no force-closure grasp' in path.read_text()


def test_large_polygon_is_drawn(tmp_path):
    V = random_simple(np.random.default_rng(5), 80)
    path = tmp_path / 'big.png'
    plot_grasp(solve(V), path)
    assert path.read_bytes()[:8] == PNG_MAGIC


@pytest.mark.parametrize('name, match', [
    ('grasp.pdf', r'has \.pdf; use \.png or \.svg'),
    ('grasp', r'has no extension'),
    ('missing/dir/grasp.png', r"directory '.*missing/dir' does not exist"),
])
def test_unwritable_plot_paths_raise_plot_error(tmp_path, name, match):
    with pytest.raises(PlotError, match=match) as info:
        plot_grasp(solve(many_parallel('sawtooth', 3)), tmp_path / name)
    assert isinstance(info.value, Grasp3Error)
    with pytest.raises(PlotError):
        check_plot_path(tmp_path / name)


def test_check_plot_path_returns_the_format(tmp_path):
    assert check_plot_path(tmp_path / 'a.Svg') == 'svg'
    assert check_plot_path('a.png') == 'png'
