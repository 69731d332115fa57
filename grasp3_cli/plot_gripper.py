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
Drawing of a gripper plan with matplotlib (PNG or SVG file, no display).

One panel: the part with its edge indices; for the best grasp each jaw or tip drawn open
(``max_opening`` apart, or at ``max_radius``) and closed at its contact, the dashed approach
path between (what the clearance rule checks), the inner normals with their friction cones,
and the gripper pose's axes at the grasp centre; with ``top`` the other grasps thin and grey,
by rank. The SVG keeps ids on the artists (``jaw1-open``, ``jaw1-closed``, ``jaw1-approach``,
``cone1``, ..., ``gripper-pose``, ``grasp2``, ...). Models: docs/grippers.md. Only
``matplotlib.figure.Figure`` is used, never pyplot (as in :mod:`.plot`).
"""

from __future__ import annotations

import math

from grasp3_core.grippers import GripperGrasp, GripperOptions, GripperPlan
import numpy as np

from .plot import check_plot_path, draw_outline, frame_axes, save_figure

__all__ = ['HAND_NAMES', 'jaw_positions', 'plot_gripper']

_JAW_COLOURS = ('#d62728', '#1f77b4', '#2ca02c')
#: The hands as the CLI's summary and the plots name them.
HAND_NAMES = {'parallel': 'parallel-jaw', 'three-jaw': 'centric three-jaw'}
_OTHER = '#868e96'


def jaw_positions(grasp: GripperGrasp, options: GripperOptions) -> tuple[np.ndarray, np.ndarray]:
    """
    Return the fingertip centres ``(closed, open)``, each (k, 2), of a grasp (input units).

    A tip of radius R touches its contact p with inner normal n at centre ``p - R n``; it
    starts ``travel`` back along its closing direction: parallel ``travel = (max_opening -
    opening) / 2`` (the jaws open ``max_opening`` wide), three-jaw ``travel = max_radius - r``
    (the tips open to ``max_radius``) -- the swept segments the clearance rule checks.
    """
    closed = np.asarray(grasp.contacts) - options.finger_radius * np.asarray(grasp.normals)
    wide = (0.5 * options.max_opening if grasp.hand == 'parallel' else options.max_radius)
    travel = max(wide - (0.5 if grasp.hand == 'parallel' else 1.0) * grasp.opening, 0.0)
    return closed, closed - travel * np.asarray(grasp.closing)


def plot_gripper(plan: GripperPlan, vertices, path) -> None:
    """
    Draw a gripper plan of the polygon ``vertices`` into the PNG or SVG file ``path``.

    Parameters
    ----------
    plan : GripperPlan
        Any plan, feasible or not (an infeasible one shows the part under the title
        "no ... grasp").
    vertices : (n, 2) array_like
        The part's vertices in input order and units (the plan's polygon).
    path : str or os.PathLike
        Output file, ending in ``.png`` or ``.svg``.

    Raises
    ------
    PlotError
        Unknown extension, missing directory, or the file cannot be written.

    """
    fmt = check_plot_path(path)
    from matplotlib.figure import Figure  # lazy: the CLI only pays for it with --plot

    V = np.asarray(vertices, dtype=float)
    o = plan.options
    name = HAND_NAMES[o.hand]
    fig = Figure(figsize=(7.6, 7.0), layout='constrained')
    ax = fig.subplots()
    best = plan.best
    span = draw_outline(ax, V, best.edges if best is not None else ())
    pts = [V]
    if best is None:
        fig.suptitle(f'no {name} grasp ({plan.n_vertices} vertices, mu = {o.mu:g})',
                     fontsize=12)
    else:
        for rank, g in enumerate(plan.grasps, start=1):
            if g != best:
                _draw_other(ax, g, rank, span)
        pts.append(_draw_best(ax, best, o, span))
        state = 'certified' if plan.certified else f'uncertified (gap {plan.gap:.2g})'
        fig.suptitle(f'optimal {name} grasp: edges {", ".join(map(str, best.edges))}    '
                     f'$\\varepsilon$ = {best.epsilon:.4f}    opening = {best.opening:.4g}    '
                     f'$\\mu$ = {o.mu:g}    {state}', fontsize=11)
        ax.legend(loc='upper center', bbox_to_anchor=(0.5, -0.06), ncol=2, fontsize=8,
                  frameon=False)
    frame_axes(ax, np.vstack(pts))
    ax.set_title(f'part ({len(V)} vertices): jaws open and closed, approach paths, '
                 'friction cones, gripper pose', fontsize=9)
    save_figure(fig, path, fmt)


def _draw_best(ax, g: GripperGrasp, o: GripperOptions, span: float) -> np.ndarray:
    """Draw the best grasp in full; return the points the view must hold."""
    from matplotlib.patches import Circle, Polygon as PolygonPatch
    closed, opened = jaw_positions(g, o)
    R = o.finger_radius
    a = math.atan(o.mu)
    cone = 0.14 * span
    pad = max(R, 0.025 * span)                   # half-width of a jaw's pad
    pos = np.asarray(g.position)
    if g.hand == 'three-jaw':
        for radius, style, label in ((o.max_radius, ':', f'tips open, r = {o.max_radius:.4g}'),
                                     (g.opening, '-', f'tips closed, r = {g.opening:.4g}')):
            ax.add_patch(Circle(tuple(pos), radius, fill=False, ls=style, lw=0.8,
                                edgecolor=_OTHER, zorder=1, label=label))
    else:
        c = np.asarray(g.contacts)
        ax.plot(c[:, 0], c[:, 1], ls=':', lw=1.0, color='#495057', zorder=4,
                label=f'closing line, opening {g.opening:.4g}')
    for k in range(len(g.edges)):
        colour = _JAW_COLOURS[k]
        p, n, d = (np.asarray(x[k]) for x in (g.contacts, g.normals, g.closing))
        t = np.array([-n[1], n[0]])
        f1 = math.cos(a) * n + math.sin(a) * t
        f2 = math.cos(a) * n - math.sin(a) * t
        wedge = PolygonPatch(np.array([p, p + cone * f1, p + cone * f2]), closed=True,
                             facecolor=colour, alpha=0.18, edgecolor=colour, lw=0.6, zorder=3)
        wedge.set_gid(f'cone{k + 1}')
        ax.add_patch(wedge)
        ax.annotate('', xy=p + cone * n, xytext=p, zorder=6,
                    arrowprops={'arrowstyle': '-|>', 'color': colour, 'lw': 1.2,
                                'mutation_scale': 11})
        side = np.array([-d[1], d[0]])
        for where, state, alpha, style in ((opened[k], 'open', 0.4, '--'),
                                           (closed[k], 'closed', 1.0, '-')):
            face = where - R * d                   # the jaw's pad behind its tip disk
            ends = np.array([face + pad * side, face - pad * side])
            (bar,) = ax.plot(ends[:, 0], ends[:, 1], color=colour, lw=4.0, alpha=alpha,
                             solid_capstyle='butt', zorder=5)
            bar.set_gid(f'jaw{k + 1}-{state}')
            if R > 0:
                ax.add_patch(Circle(tuple(where), R, facecolor=colour if state == 'closed'
                                    else 'none', edgecolor=colour, ls=style, lw=1.0,
                                    alpha=alpha, zorder=6))
        (path,) = ax.plot([opened[k][0], closed[k][0]], [opened[k][1], closed[k][1]],
                          ls='--', lw=1.0, color=colour, zorder=5)
        path.set_gid(f'jaw{k + 1}-approach')
        ax.plot(*p, 'o', color=colour, ms=6, mec='white', mew=1.0, zorder=7,
                label=f'jaw {k + 1}: edge {g.edges[k]}, margin {math.degrees(g.margins[k]):.1f}°')
    x = np.asarray(g.x_axis)
    y = np.array([-x[1], x[0]])                    # y = z x x, z the plane normal (REP 103)
    axis = 0.12 * span
    for vec, colour, label in ((x, '#c92a2a', 'pose x (jaw 1 closing)'),
                               (y, '#2b8a3e', 'pose y')):
        (line,) = ax.plot([pos[0], pos[0] + axis * vec[0]], [pos[1], pos[1] + axis * vec[1]],
                          color=colour, lw=2.0, zorder=8, label=label)
        line.set_gid('gripper-pose')
    ax.plot(*pos, 's', color='#212529', ms=5, zorder=9)
    out = [opened + R + pad, opened - R - pad, pos + axis * np.vstack((x, y))]
    if g.hand == 'three-jaw':                      # the open circle
        out.append(pos + o.max_radius * np.array([[1.0, 1.0], [-1.0, -1.0]]))
    return np.vstack(out)


def _draw_other(ax, g: GripperGrasp, rank: int, span: float) -> None:
    """Draw a listed grasp thin and grey: its contacts joined (parallel) or to its centre."""
    c = np.asarray(g.contacts)
    pos = np.asarray(g.position)
    lines = [c] if g.hand == 'parallel' else [np.array([pos, q]) for q in c]
    for seg in lines:
        (line,) = ax.plot(seg[:, 0], seg[:, 1], lw=0.8, color=_OTHER, alpha=0.8, zorder=3)
        line.set_gid(f'grasp{rank}')
    ax.plot(c[:, 0], c[:, 1], 'o', color=_OTHER, ms=3.5, zorder=3)
    ax.text(pos[0], pos[1] + 0.015 * span, f'#{rank}', color=_OTHER, fontsize=7,
            ha='center', va='bottom', zorder=3)
