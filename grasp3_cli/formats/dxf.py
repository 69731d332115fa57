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
DXF drawings: the outer closed loop of a part's outline, in metres (ezdxf).

Every LINE, ARC, CIRCLE, ELLIPSE, LWPOLYLINE and POLYLINE (with bulges: arcs) and SPLINE of the
model space, and of block references (INSERT, exploded recursively with their transformation),
is turned into a path (``ezdxf.path.make_path``) and flattened so that no chord is farther than
``chord`` metres from the curve; the pieces are snapped together at a tenth of the chord and
polygonized (shapely). The outline is the exterior of the largest closed loop by area (holes
and loops inside it are ignored; with several separate loops the largest is taken and a note
says so). Drawing units come from ``$INSUNITS``; a unitless drawing needs ``units``.
"""

from __future__ import annotations

from grasp3_core.errors import InputFormatError
import numpy as np
import numpy.typing as npt
import shapely

from ._extra import require

__all__ = ['DEFAULT_CHORD', 'DXF_EXTENSIONS', 'UNITS', 'read_dxf']

#: File name endings read as DXF drawings.
DXF_EXTENSIONS = ('.dxf',)
#: Default chord tolerance of curves [m] (0.1 mm).
DEFAULT_CHORD = 1e-4
#: Unit names accepted by ``--units`` and their length in metres.
UNITS = {'mm': 1e-3, 'cm': 1e-2, 'm': 1.0, 'in': 0.0254, 'ft': 0.3048, 'um': 1e-6}
#: ``$INSUNITS`` codes of the DXF reference and their length in metres (0: unitless).
_INSUNITS = {1: 0.0254, 2: 0.3048, 4: 1e-3, 5: 1e-2, 6: 1.0, 8: 2.54e-8, 9: 2.54e-5,
             10: 0.9144, 12: 1e-10, 13: 1e-9, 14: 1e-6, 15: 0.1, 16: 10.0, 17: 100.0}
#: Entity types that are part of an outline.
_CURVES = ('LINE', 'ARC', 'CIRCLE', 'ELLIPSE', 'LWPOLYLINE', 'POLYLINE', 'SPLINE')
#: Deepest nesting of block references followed.
_MAX_BLOCK_DEPTH = 16


def _entities(ezdxf_module, layout, depth: int = 0):
    for e in layout:
        kind = e.dxftype()
        if kind == 'INSERT' and depth < _MAX_BLOCK_DEPTH:
            yield from _entities(ezdxf_module, e.virtual_entities(), depth + 1)
        elif kind in _CURVES:
            yield e


def read_dxf(path: str, *, units: str | None = None,
             chord: float = DEFAULT_CHORD) -> tuple[npt.NDArray[np.float64], list[str]]:
    """
    Read the outer closed loop of a DXF drawing; return ``(vertices [m], notes)``.

    Parameters
    ----------
    path : str
        The drawing.
    units : str or None
        Drawing unit (a key of :data:`UNITS`); overrides ``$INSUNITS``; required when the
        drawing is unitless.
    chord : float
        Largest distance of a chord from its curve [m].

    Raises
    ------
    InputFormatError
        Unreadable file, unitless without ``units``, no closed outline.

    """
    ezdxf = require('ezdxf', path, 'DXF drawings')
    epath = require('ezdxf.path', path, 'DXF drawings')
    try:
        doc = ezdxf.readfile(path)
    except FileNotFoundError:
        raise InputFormatError(f'{path}: no such file') from None
    except (IOError, ezdxf.DXFStructureError, ezdxf.DXFError, UnicodeDecodeError) as exc:
        raise InputFormatError(f'{path}: not a readable DXF drawing ({exc})') from None
    notes: list[str] = []
    if units is not None:
        scale = UNITS[units]
    else:
        code = int(doc.header.get('$INSUNITS', 0))
        if code not in _INSUNITS:
            raise InputFormatError(f'{path}: the drawing has no length unit ($INSUNITS {code}): '
                                   f"give --units ({', '.join(UNITS)})")
        scale = _INSUNITS[code]
    distance = chord / scale
    lines = []
    for e in _entities(ezdxf, doc.modelspace()):
        try:
            p = epath.make_path(e)
        except Exception:   # noqa: BLE001 -- an entity ezdxf cannot trace is not outline
            continue
        pts = [(v.x, v.y) for v in p.flattening(distance=distance)]
        if len(pts) >= 2:
            lines.append(shapely.LineString(pts))
    if not lines:
        raise InputFormatError(f'{path}: no lines, arcs, polylines or splines in the drawing')
    work = shapely.set_precision(shapely.MultiLineString(lines), distance / 10.0)
    loops = [g for g in shapely.get_parts(shapely.polygonize(
        shapely.get_parts(shapely.unary_union(work)))) if g.area > 0]
    if not loops:
        raise InputFormatError(f'{path}: no closed outline (the lines do not close a loop within '
                               f'{chord / 10.0:g} m)')
    outer = max(loops, key=lambda g: g.area)
    # Faces of one outline (a part with holes or inner lines) lie inside its exterior.
    shell = shapely.Polygon(outer.exterior)
    for g in loops:
        shell = shapely.union(shell, shapely.Polygon(g.exterior)) if shell.intersects(g) \
            else shell
    shell = max(shapely.get_parts(shell), key=lambda g: g.area)
    separate = [g for g in loops if not shell.buffer(distance).contains(g)]
    if separate:
        notes.append(f'{path}: {len(separate) + 1} separate closed loops: took the largest '
                     f'by area ({shell.area * scale ** 2:.6g} m^2)')
    shell = shapely.geometry.polygon.orient(shapely.Polygon(shell.exterior))
    return np.asarray(shell.exterior.coords)[:-1] * scale, notes
