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

"""The picture of ``grasp3 locate --plot``: the observation, the located model, its grasps."""

from __future__ import annotations

from typing import Any, Mapping

from grasp3_core.catalogue import Location
import numpy as np

from .plot import check_plot_path, frame_axes, save_figure

__all__ = ['plot_location']

#: A colour per hand, and the observation's and the model's.
_HAND_COLOURS = {'three-finger': '#d62728', 'parallel': '#1f77b4', 'three-jaw': '#2ca02c',
                 'fingers': '#9467bd', 'fixture': '#8c564b'}
_OBSERVED, _MODEL = '#6c757d', '#0b7285'


def plot_location(loc: Location, observed: Any, path: str) -> None:
    """
    Draw the observed outline, the located model over it and each hand's contacts.

    Raises
    ------
    PlotError
        Unknown extension, missing directory, or the file cannot be written.

    """
    fmt = check_plot_path(path)
    from matplotlib.figure import Figure  # lazy: only --plot pays for matplotlib
    obs = np.asarray(observed, dtype=float)
    fig = Figure(figsize=(6.8, 6.0), layout='constrained')
    ax = fig.subplots()
    ring = np.vstack([obs, obs[:1]])
    ax.fill(ring[:, 0], ring[:, 1], color='#e9ecef', zorder=0)
    ax.plot(ring[:, 0], ring[:, 1], color=_OBSERVED, lw=1.0, label='observed outline')
    pts = [obs]
    if loc.outline is not None:
        M = np.vstack([loc.outline, loc.outline[:1]])
        ax.plot(M[:, 0], M[:, 1], color=_MODEL, lw=1.6, label=f'model {loc.part}')
        pts.append(loc.outline)
    for hand, plan in loc.grasps.items():
        C = _contacts(hand, plan)
        if len(C):
            ax.plot(C[:, 0], C[:, 1], 'o', ms=7, color=_HAND_COLOURS.get(hand, 'k'),
                    label=hand)
            pts.append(C)
        if hand == 'three-finger' and plan.get('center') is not None:
            ax.plot(*plan['center'], '+', ms=12, mew=2, color=_HAND_COLOURS[hand])
    if loc.part is None:
        title = 'no model fits' + (' (planned on the observation)' if loc.grasps else '')
    else:
        s = loc.score
        assert s is not None
        title = (f'{loc.part}: cost {s.cost:.3f}, inliers {s.inliers:.2f}, '
                 f'coverage {s.coverage:.2f}')
    ax.set_title(title, fontsize=11)
    frame_axes(ax, np.vstack(pts))
    ax.legend(loc='best', fontsize=8)
    save_figure(fig, path, fmt)


def _contacts(hand: str, plan: Mapping[str, Any]) -> np.ndarray:
    """Return the best grasp's contacts of one hand's JSON (k, 2), observation frame."""
    if hand == 'fixture':
        fx = plan.get('fixtures') or []
        pts = fx[0].get('contacts_observed', []) if fx else []
    else:
        pts = plan.get('contacts') or []
    return np.asarray(pts, dtype=float).reshape(-1, 2)
