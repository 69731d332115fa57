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
Drawing of a grasp result with matplotlib (PNG or SVG file, no display).

Two panels: the part (the polygon with its edge indices in input order, the three contacts,
the inward normals and their lines meeting at the concurrency centre, the tolerance disk) and
the unit circle (paper, II, Fig. 1: every edge's normal direction q_i, the chosen three, their
triangle and the residual disk of radius ``rho_con``). Only ``matplotlib.figure.Figure`` is
used, never pyplot: no GUI backend is selected and the caller's matplotlib state is left alone.
"""

from __future__ import annotations

import importlib.util
import os

from grasp3_core.errors import Grasp3Error
from grasp3_core.geometry import inner_normals
from grasp3_core.polygon import validate_polygon
from grasp3_core.result import GraspResult
import numpy as np

__all__ = ['PLOT_FORMATS', 'PlotError', 'check_plot_path', 'draw_outline', 'frame_axes',
           'plot_grasp', 'save_figure']

#: File extensions :func:`plot_grasp` can write.
PLOT_FORMATS = ('png', 'svg')

_FINGER_COLOURS = ('#d62728', '#1f77b4', '#2ca02c')
_EDGE_LABEL_LIMIT = 60  # label every edge up to this many; beyond, only the contacted ones


class PlotError(Grasp3Error, ValueError):
    """The plot cannot be written (bad extension, missing directory, I/O, no matplotlib)."""


#: The one line when matplotlib is not installed (it is the ``plot`` extra, setup.py).
PLOT_EXTRA = "--plot needs the 'plot' extra: pip install grasp3-planner[plot]"


def check_plot_path(path) -> str:
    """
    Check that a grasp plot can be written to ``path``; return its format.

    Raises
    ------
    PlotError
        The extension is not one of :data:`PLOT_FORMATS`, the directory
        does not exist, or matplotlib is not installed (:data:`PLOT_EXTRA`).

    Examples
    --------
    >>> check_plot_path('grasp.SVG')
    'svg'

    """
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower().lstrip('.')
    if ext not in PLOT_FORMATS:
        shown = f'.{ext}' if ext else 'no extension'
        raise PlotError(f'plot file {path!r} has {shown}; use .png or .svg')
    folder = os.path.dirname(path) or '.'
    if not os.path.isdir(folder):
        raise PlotError(f'cannot write plot {path!r}: directory {folder!r} does not exist')
    if importlib.util.find_spec('matplotlib') is None:
        raise PlotError(PLOT_EXTRA)
    return ext


def plot_grasp(result: GraspResult, path) -> None:
    """
    Draw ``result`` into the PNG or SVG file ``path`` (format by extension).

    Parameters
    ----------
    result : GraspResult
        Any result, feasible or not (an infeasible one shows the polygon and
        its q's under the title "no force-closure grasp").
    path : str or os.PathLike
        Output file, ending in ``.png`` or ``.svg``.

    Raises
    ------
    PlotError
        Unknown extension, missing directory, or the file cannot be written.

    """
    fmt = check_plot_path(path)
    from matplotlib.figure import Figure  # lazy: the CLI only pays for it with --plot

    fig = Figure(figsize=(11.0, 5.4), layout='constrained')
    ax_part, ax_circle = fig.subplots(1, 2, width_ratios=(1.25, 1.0))
    normals_all = _inner_normals(result.vertices)
    _draw_part(ax_part, result)
    _draw_circle(ax_circle, result, normals_all)
    if result.feasible:
        a, b, c = result.edges
        fig.suptitle(f'optimal three-finger grasp: edges {a}, {b}, {c}    '
                     f'$\\rho_{{con}}$ = {result.rho_con:.4f}    '
                     f'$\\rho_{{max}}$ = {result.rho_max:.4f}    '
                     f'$\\alpha_{{max}}$ = {np.degrees(result.alpha_max):.2f}°',
                     fontsize=12)
    else:
        fig.suptitle(f'no force-closure grasp ({result.n_vertices} vertices): '
                     '$\\rho_{con}$ = 0', fontsize=12)
    save_figure(fig, path, fmt)


def save_figure(fig, path, fmt: str, *, dpi: int = 130, tight: bool = True) -> None:
    """Write ``fig`` to ``path`` in format ``fmt``; an I/O failure is a :class:`PlotError`."""
    crop = {'bbox_inches': 'tight', 'pad_inches': 0.15} if tight else {}
    try:
        fig.savefig(os.fspath(path), format=fmt, dpi=dpi, **crop)
    except OSError as exc:
        raise PlotError(f'cannot write plot {os.fspath(path)!r}: '
                        f'{exc.strerror or exc}') from None


def _inner_normals(V: np.ndarray) -> np.ndarray:
    """Return the unit inner normals of the edges of the (validated) vertices V."""
    return inner_normals(V, validate_polygon(V, max_vertices=len(V)).orientation)


def draw_outline(ax, V: np.ndarray, chosen) -> float:
    """
    Draw the polygon V (filled, its vertices, its edge indices); return its span.

    Edge i (vertex i to i + 1, input order) is labelled just inside the part, in bold when
    it is in ``chosen``; beyond ``_EDGE_LABEL_LIMIT`` edges only the chosen ones are.
    """
    n = len(V)
    closed = np.vstack((V, V[:1]))
    span = float(np.ptp(V, axis=0).max())
    ax.fill(V[:, 0], V[:, 1], facecolor='#e9ecef', edgecolor='none', zorder=0)
    ax.plot(closed[:, 0], closed[:, 1], color='#343a40', lw=1.4, zorder=2)
    ax.plot(V[:, 0], V[:, 1], 'o', color='#343a40', ms=2.5, zorder=2)

    chosen = set(chosen)
    # labels just inside the part: the fingers come from outside
    inward = _inner_normals(V)
    mids = 0.5 * (V + np.roll(V, -1, axis=0))
    for i in range(n):
        if n > _EDGE_LABEL_LIMIT and i not in chosen:
            continue
        p = mids[i] + 0.03 * span * inward[i]
        ax.text(p[0], p[1], str(i), ha='center', va='center', zorder=3,
                fontsize=8 if i not in chosen else 9,
                color='#868e96' if i not in chosen else '#212529',
                fontweight='bold' if i in chosen else 'normal')
    return span


def frame_axes(ax, pts: np.ndarray) -> None:
    """Fit the view to the points ``pts`` with a margin: equal aspect, light grid."""
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.06 * float((hi - lo).max())
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect('equal', adjustable='box')
    ax.grid(True, lw=0.4, color='#dee2e6')
    ax.set_axisbelow(True)
    ax.tick_params(labelsize=8)


def _draw_part(ax, result: GraspResult) -> None:
    V = np.asarray(result.vertices, dtype=float)
    n = len(V)
    span = draw_outline(ax, V, result.edges)

    if result.feasible:
        c = np.asarray(result.center, dtype=float)
        from matplotlib.patches import Circle
        ax.add_patch(Circle((float(c[0]), float(c[1])), result.tolerance,
                            facecolor='#ffd43b', alpha=0.45,
                            edgecolor='#f08c00', lw=1.0, zorder=4,
                            label=f'tolerance disk, r = {result.tolerance:.4g}'))
        arrow = 0.16 * span
        for k, (p, nrm, f) in enumerate(zip(result.contacts, result.normals, result.forces)):
            colour = _FINGER_COLOURS[k]
            ax.plot([p[0], c[0]], [p[1], c[1]], ls='--', lw=1.0, color=colour, zorder=5)
            ax.annotate('', xy=p, xytext=p - arrow * np.asarray(nrm),
                        arrowprops={'arrowstyle': '-|>', 'color': colour, 'lw': 2.2,
                                    'mutation_scale': 16}, zorder=6)
            ax.plot(*p, 'o', color=colour, ms=7, mec='white', mew=1.0, zorder=7,
                    label=f'finger {k + 1}: edge {result.edges[k]}, force {f:.3f}')
        ax.plot(*c, 'x', color='#212529', ms=8, mew=2.0, zorder=8, label='centre')
        # the fingers push from outside: make room for their arrows
        pts = np.vstack((V, result.contacts - arrow * np.asarray(result.normals), c[None]))
    else:
        pts = V
    frame_axes(ax, pts)
    ax.set_title(f'part ({n} vertices): contacts, inward normals, centre', fontsize=10)
    if result.feasible:
        ax.legend(loc='upper center', bbox_to_anchor=(0.5, -0.06), ncol=2, fontsize=8,
                  frameon=False)


def _draw_circle(ax, result: GraspResult, normals_all: np.ndarray) -> None:
    from matplotlib.patches import Circle, Polygon as PolygonPatch
    t = np.linspace(0.0, 2.0 * np.pi, 361)
    ax.plot(np.cos(t), np.sin(t), color='#adb5bd', lw=1.0, zorder=1)
    ax.plot([-1.15, 1.15], [0, 0], color='#e9ecef', lw=0.8, zorder=0)
    ax.plot([0, 0], [-1.15, 1.15], color='#e9ecef', lw=0.8, zorder=0)
    ax.plot(normals_all[:, 0], normals_all[:, 1], 'o', color='#adb5bd', ms=4, zorder=2,
            label=f'q_i of all {len(normals_all)} edges')
    if result.feasible:
        Q = np.asarray(result.normals, dtype=float)
        ax.add_patch(PolygonPatch(Q, closed=True, facecolor='#d0ebff', edgecolor='#1c7ed6',
                                  lw=1.3, alpha=0.8, zorder=2))
        ax.add_patch(Circle((0, 0), result.rho_con, facecolor='#74c0fc', edgecolor='#1864ab',
                            lw=1.0, alpha=0.6, zorder=3,
                            label=f'residual disk, ρ_con = {result.rho_con:.4f}'))
        for k, (q, e) in enumerate(zip(Q, result.edges)):
            colour = _FINGER_COLOURS[k]
            ax.plot([0, q[0]], [0, q[1]], color=colour, lw=0.9, alpha=0.7, zorder=4)
            ax.plot(*q, 'o', color=colour, ms=8, mec='white', mew=1.0, zorder=5)
            ax.text(1.12 * q[0], 1.12 * q[1], f'q{e}', ha='center', va='center',
                    color=colour, fontsize=9, fontweight='bold')
        _mark_largest_gap(ax, Q)
        ax.set_title('unit circle: normal directions, triangle, residual disk', fontsize=10)
    else:
        ax.set_title('unit circle: normal directions q_i', fontsize=10)
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-1.3, 1.3)
    ax.set_aspect('equal')
    ax.set_xticks([])
    ax.set_yticks([])
    for side in ax.spines.values():
        side.set_visible(False)
    ax.legend(loc='upper center', bbox_to_anchor=(0.5, -0.02), ncol=2, fontsize=8,
              frameon=False)


def _mark_largest_gap(ax, Q: np.ndarray) -> None:
    """Draw the arc of the largest angular gap alpha_max between the chosen normals."""
    ang = np.sort(np.arctan2(Q[:, 1], Q[:, 0]) % (2 * np.pi))
    gaps = np.diff(np.append(ang, ang[0] + 2 * np.pi))
    k = int(np.argmax(gaps))
    t = np.linspace(ang[k], ang[k] + gaps[k], 90)
    ax.plot(0.16 * np.cos(t), 0.16 * np.sin(t), color='#212529', lw=1.2, zorder=6,
            label=f'largest gap α_max = {np.degrees(gaps[k]):.2f}°')
