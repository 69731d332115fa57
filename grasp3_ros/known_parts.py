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
Known parts in the node: the catalogue file read and checked, kept per process, and located.

No ROS here: the worker processes import this module. Each process reads the file of the
``catalogue`` parameter once and keeps it while the file is the same (path, size, mtime,
inode); :func:`locate_part` is a worker's call for one ``locate_part`` request (the
catalogue never travels with a request). docs/ros.md, "Known parts".
"""

from __future__ import annotations

from dataclasses import dataclass
import json
import os
import threading
import time
from typing import Any

from grasp3_core.catalogue import Catalogue, options_to_dict
from grasp3_core.errors import CatalogueError, Grasp3Error
import numpy as np

__all__ = ['CatalogueInfo', 'Located', 'catalogue_info', 'file_key', 'keep_catalogue',
           'load_catalogue', 'locate_part', 'read_catalogue']

#: What identifies one version of a file: (size, mtime in ns, inode, device).
FileKey = tuple[int, int, int, int]


@dataclass(frozen=True)
class CatalogueInfo:
    """What the node says of a catalogue file: its models, hands and size (bytes)."""

    path: str
    models: int
    hands: tuple[str, ...]
    size: int

    def summary(self) -> str:
        """Say it in a few words: ``parts.json (20 models; hands three-finger, parallel)``."""
        hands = ', '.join(self.hands) or 'no hands'
        return f"{self.path} ({self.models} model{'' if self.models == 1 else 's'}; {hands})"


@dataclass(frozen=True)
class Located:
    """
    A worker's answer to one locate: what the node turns into messages.

    Attributes
    ----------
    location : dict
        :meth:`grasp3_core.Location.to_dict` (the JSON of ``grasp3 locate --json``) with
        ``time_s`` (the locate) and ``load_s`` (reading the catalogue; 0 when kept).
    hands : dict
        The catalogue's hands, in its order: name -> its options' JSON (the file's).
    candidate_outline : (n, 2) array or None
        When no model fits: the best candidate's outline in its pose (the observation's
        coordinates), to draw; else None.

    """

    location: dict[str, Any]
    hands: dict[str, dict[str, Any]]
    candidate_outline: np.ndarray | None = None


def file_key(path: str) -> FileKey:
    """Give the version of the file ``path`` (raise a CatalogueError naming it if none)."""
    try:
        st = os.stat(path)
    except OSError as exc:
        raise CatalogueError(f'cannot read the catalogue file {path}: '
                             f'{exc.strerror or exc}') from None
    return (st.st_size, st.st_mtime_ns, st.st_ino, st.st_dev)


def read_catalogue(path: str) -> Catalogue:
    """
    Read and check a catalogue file (``grasp3 catalogue build``'s JSON).

    Raises
    ------
    Grasp3Error
        One line naming the file: it cannot be read, is not JSON, not a grasp3 catalogue,
        of a newer version, or a field or model is bad (``Catalogue.from_dict``'s errors).

    """
    try:
        with open(path, encoding='utf-8') as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) else 'not UTF-8 text'
        raise CatalogueError(f'cannot read the catalogue file {path}: '
                             f'{reason or exc}') from None
    try:
        data = json.loads(text)
    except ValueError as exc:
        raise CatalogueError(f'the catalogue file {path} is not JSON ({exc})') from None
    try:
        return Catalogue.from_dict(data)
    except Grasp3Error as exc:
        raise type(exc)(f'the catalogue file {path}: {exc}') from None


_lock = threading.Lock()
#: This process's catalogue: (path, its file's key, the catalogue); one at a time.
_kept: tuple[str, FileKey, Catalogue] | None = None
#: What :func:`catalogue_info` found, by (path, key).
_infos: dict[tuple[str, FileKey], CatalogueInfo] = {}


def load_catalogue(path: str) -> tuple[Catalogue, float]:
    """
    Give the catalogue of ``path`` and the seconds spent reading it (0: kept from before).

    The process keeps the last one read while its file is unchanged; a file rewritten in
    place or replaced (``catalogue build`` writes atomically) is read again.
    """
    global _kept
    key = file_key(path)
    with _lock:
        if _kept is not None and _kept[:2] == (path, key):
            return _kept[2], 0.0
    start = time.perf_counter()
    catalogue = read_catalogue(path)
    with _lock:
        _kept = (path, key, catalogue)
    return catalogue, time.perf_counter() - start


def keep_catalogue(path: str) -> float:
    """Read the catalogue of ``path`` into this process now (a worker's warm-up): the seconds."""
    return load_catalogue(path)[1]


def catalogue_info(path: str) -> CatalogueInfo:
    """Read and check ``path`` (once per version of the file); give its :class:`CatalogueInfo`."""
    key = file_key(path)
    with _lock:
        info = _infos.get((path, key))
    if info is None:
        catalogue = read_catalogue(path)
        info = CatalogueInfo(path, len(catalogue), tuple(catalogue.hands), key[0])
        with _lock:
            _infos.clear()
            _infos[(path, key)] = info
    return info


def locate_part(path: str, vertices: np.ndarray, options: dict[str, Any]) -> Located:
    """
    Locate one observed outline in the catalogue of ``path`` (a worker's call).

    Parameters
    ----------
    path : str
        The catalogue file (read once per process and version of the file).
    vertices : (n, 2) float64 array
        The observed outline, in the observation's in-plane coordinates [m].
    options : dict
        Keyword arguments of :meth:`grasp3_core.Catalogue.locate` (``noise``, ``min_noise``,
        ``max_noise``, ``min_inliers``, ``min_coverage``, ``plan_unknown``,
        ``max_vertices``).

    Returns
    -------
    Located

    Raises
    ------
    Grasp3Error
        A bad catalogue file (one line naming it), observation or option.

    """
    catalogue, load_s = load_catalogue(path)
    start = time.perf_counter()
    loc = catalogue.locate(vertices, **options)
    location = loc.to_dict()
    location.update(time_s=time.perf_counter() - start, load_s=load_s)
    outline = None
    if loc.part is None and loc.candidates:
        best = loc.candidates[0]
        outline = best.pose.apply(catalogue[best.part].vertices)
    hands = {h: options_to_dict(h, o) for h, o in catalogue.hands.items()}
    return Located(location, hands, outline)
