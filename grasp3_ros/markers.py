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
RViz markers of each plan: the ``MarkerArray`` that ``grasp_markers`` publishes.

One array per plan, in the input's frame (a fixture's: the plate's), first a ``DELETEALL``
with an empty namespace, then one namespace per part of the drawing; sizes follow
``marker_scale``, colours are opaque. :func:`grasp_markers` draws three fingers,
:func:`gripper_markers` a gripper, :func:`finger_markers` m fingers on their candidates,
:func:`fixture_markers` a fixture on its plate. The layouts, namespace by namespace:
docs/ros.md ("Node interface", "Grippers: Markers", "Markers of plan_fingers and plan_fixture").
"""

from __future__ import annotations

from typing import Any

from geometry_msgs.msg import Point
from grasp3_ros.conversions import pose_from_contact, SpatialGrasp
import numpy as np
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

__all__ = ['CATALOGUE_NAMESPACE', 'FINGER_NAMESPACES', 'FIXTURE_NAMESPACES',
           'GRIPPER_NAMESPACES', 'KEEP_OUT_NAMESPACE', 'MARKER_NAMESPACES', 'MAX_HOLE_MARKERS',
           'finger_markers', 'fixture_markers', 'grasp_markers', 'gripper_markers',
           'gripper_parts', 'keep_out_markers', 'location_markers', 'three_finger_parts']

#: Namespaces of the markers, in publishing order (after the DELETEALL).
MARKER_NAMESPACES = ('polygon', 'contacts', 'normals', 'center', 'text')
#: Namespaces of a gripper plan's markers, in publishing order (after the DELETEALL).
GRIPPER_NAMESPACES = ('polygon', 'gripper_tips', 'gripper_open', 'gripper_approach',
                      'gripper_axes', 'text')
#: Namespace of the keep-out outlines (present only when the plan had keep-out polygons; they
#: come right after ``polygon``).
FINGER_NAMESPACES = ('polygon', 'finger_candidates', 'finger_contacts', 'text')
FIXTURE_NAMESPACES = ('fixture_holes', 'fixture_pins', 'fixture_clamp', 'fixture_part',
                      'fixture_normals', 'text')
KEEP_OUT_NAMESPACE = 'keep_out'
#: Namespace of the located model's markers (``locate_part``): its outline (id 0), its x axis
#: (id 1) and a text (id 2); each hand's grasp follows in ``<hand>/<namespace>``.
CATALOGUE_NAMESPACE = 'catalogue'
#: Most holes drawn along each side of the plate (a window around the part beyond it).
MAX_HOLE_MARKERS = 100

_OUTLINE = ColorRGBA(r=0.85, g=0.85, b=0.85, a=1.0)
_ARROW = ColorRGBA(r=0.9, g=0.2, b=0.1, a=1.0)
_NORMAL = ColorRGBA(r=0.2, g=0.5, b=0.95, a=1.0)
_CENTER = ColorRGBA(r=1.0, g=0.8, b=0.1, a=1.0)
_TEXT = ColorRGBA(r=1.0, g=1.0, b=1.0, a=1.0)
_KEEP_OUT = ColorRGBA(r=1.0, g=0.0, b=0.0, a=1.0)
_TIP = ColorRGBA(r=0.3, g=0.3, b=0.35, a=1.0)
_TIP_OPEN = ColorRGBA(r=0.65, g=0.65, b=0.7, a=1.0)
_CANDIDATE = ColorRGBA(r=0.3, g=0.8, b=0.3, a=1.0)
_HOLE = ColorRGBA(r=0.5, g=0.5, b=0.5, a=1.0)
_PIN = ColorRGBA(r=0.2, g=0.4, b=0.9, a=1.0)
_CLAMP = ColorRGBA(r=0.9, g=0.5, b=0.1, a=1.0)
_LOCATED = ColorRGBA(r=0.1, g=0.85, b=0.3, a=1.0)
_UNFIT = ColorRGBA(r=0.5, g=0.5, b=0.5, a=1.0)
_AXES = (ColorRGBA(r=1.0, g=0.0, b=0.0, a=1.0), ColorRGBA(r=0.0, g=1.0, b=0.0, a=1.0),
         ColorRGBA(r=0.0, g=0.0, b=1.0, a=1.0))


def _point(p) -> Point:
    return Point(x=float(p[0]), y=float(p[1]), z=float(p[2]))


def _marker(header, ns: str, kind: int, scale, color: ColorRGBA) -> Marker:
    m = Marker()
    m.header = header
    m.ns = ns
    m.id = 0
    m.type = kind
    m.action = Marker.ADD
    m.pose.orientation.w = 1.0       # points are given in the header frame itself
    m.scale.x, m.scale.y, m.scale.z = (float(s) for s in scale)
    m.color = color
    return m


def _start(plane: Any, header, s: float) -> list[Marker]:
    """Give the first markers of every array: the ``DELETEALL`` and the outline."""
    clear = Marker()
    clear.header = header
    clear.ns = ''
    clear.action = Marker.DELETEALL
    outline = _marker(header, 'polygon', Marker.LINE_STRIP, (0.4 * s, 0.0, 0.0), _OUTLINE)
    pts = plane.points
    outline.points = [_point(p) for p in pts] + ([_point(pts[0])] if len(pts) else [])
    return [clear, outline]


def _text(header, anchor, label: str, s: float) -> Marker:
    text = _marker(header, 'text', Marker.TEXT_VIEW_FACING, (0.0, 0.0, 3.0 * s), _TEXT)
    text.pose.position = _point(anchor)
    text.text = label
    return text


def _arrows(header, ns: str, contacts, normals, s: float) -> list[Marker]:
    """Make ``ARROW`` markers (ids 0, 1, ...) ``10 s`` long, ending at each contact along ``n``."""
    out = []
    for i, (c, n) in enumerate(zip(contacts, normals)):
        arrow = _marker(header, ns, Marker.ARROW, (s, 2.0 * s, 3.0 * s), _ARROW)
        arrow.id = i
        arrow.points = [_point(c - 10.0 * s * n), _point(c)]
        out.append(arrow)
    return out


def keep_out_markers(keep_out, header, *, scale: float = 0.005) -> list[Marker]:
    """
    Make red closed ``LINE_STRIP`` markers (ns ``keep_out``, ids 0, 1, ...), one per polygon.

    Parameters
    ----------
    keep_out : sequence of (m, 3) array-likes
        Keep-out polygons in the message frame [m] (e.g. ``plane.to_space`` of the in-plane
        coordinates the core used).
    header : std_msgs.msg.Header
        Frame and stamp, copied to every marker.
    scale : float
        Arrow shaft diameter of the grasp markers [m]; the line width is 0.4 of it.

    """
    out = []
    for i, poly in enumerate(keep_out):
        pts = np.asarray(poly, dtype=np.float64).reshape(-1, 3)
        m = _marker(header, KEEP_OUT_NAMESPACE, Marker.LINE_STRIP, (0.4 * float(scale), 0.0, 0.0),
                    _KEEP_OUT)
        m.id = i
        m.points = [_point(p) for p in pts] + ([_point(pts[0])] if len(pts) else [])
        out.append(m)
    return out


def grasp_markers(grasp: SpatialGrasp, header, *, scale: float = 0.005,
                  keep_out=()) -> MarkerArray:
    """
    Make the marker array of a grasp (see the module docstring for its layout).

    Parameters
    ----------
    grasp : SpatialGrasp
        The grasp in the message frame (:func:`grasp3_ros.conversions.grasp_in_space`).
    header : std_msgs.msg.Header
        Frame and stamp of the input polygon, copied to every marker.
    scale : float
        Arrow shaft diameter [m]; line widths, arrow length and text height follow it.
    keep_out : sequence of (m, 3) array-likes
        Keep-out polygons of the plan in the message frame, drawn by :func:`keep_out_markers`
        right after the outline (none: no ``keep_out`` markers).

    """
    s = float(scale)
    markers = _start(grasp.plane, header, s)
    markers.extend(keep_out_markers(keep_out, header, scale=s))
    markers.extend(three_finger_parts(grasp, header, s))
    return MarkerArray(markers=markers)


def three_finger_parts(grasp: SpatialGrasp, header, s: float) -> list[Marker]:
    """Make a three-finger grasp's own markers: ``contacts``, ``normals``, ``center``, ``text``."""
    r = grasp.result
    pts = grasp.plane.points
    lift = grasp.plane.normal * 2.0 * s      # keeps the text off the part's face
    markers = []
    if r.feasible:
        markers.extend(_arrows(header, 'contacts', grasp.contacts, grasp.normals, s))
        normals = _marker(header, 'normals', Marker.LINE_LIST, (0.25 * s, 0.0, 0.0), _NORMAL)
        normals.points = [q for c in grasp.contacts for q in (_point(c), _point(grasp.center))]
        markers.append(normals)
        center = _marker(header, 'center', Marker.SPHERE, (2.0 * s,) * 3, _CENTER)
        center.pose.position = _point(grasp.center)
        markers.append(center)
        assert grasp.center is not None      # feasible: the concurrency point exists
        anchor = grasp.center + lift
        label = f'rho_con = {r.rho_con:.4f}'
    else:
        anchor = (pts.mean(axis=0) if len(pts) else np.zeros(3)) + lift
        label = 'no force-closure grasp'
    markers.append(_text(header, anchor, label, s))
    return markers


def gripper_markers(grasp: Any, plane: Any, options: Any, header, *,
                    scale: float = 0.005) -> MarkerArray:
    """
    Make the marker array of a gripper grasp (the module docstring has its layout).

    Parameters
    ----------
    grasp : grasp3_ros.gripper_conversions.SpatialGripperGrasp or None
        The best grasp in the message frame; None: the polygon has no feasible grasp.
    plane : PlanarPolygon
        The polygon's plane (its outline is drawn).
    options : grasp3_core.GripperOptions
        The plan's options: the hand, ``finger_radius`` (the tips' radius; drawn with radius
        ``scale`` when 0), ``max_opening`` / ``max_radius`` (where the jaws start).
    header : std_msgs.msg.Header
        Frame and stamp of the input polygon, copied to every marker.
    scale : float
        Arrow shaft diameter [m]; tip heights, arrow lengths and the text height follow it.

    """
    s = float(scale)
    return MarkerArray(markers=_start(plane, header, s)
                       + gripper_parts(grasp, plane, options, header, s))


def gripper_parts(grasp: Any, plane: Any, options: Any, header, s: float) -> list[Marker]:
    """Make a gripper grasp's own markers (:func:`gripper_markers` without the outline)."""
    lift = plane.normal * 2.0 * s
    markers: list[Marker] = []
    if grasp is None:
        anchor = (plane.points.mean(axis=0) if len(plane.points) else np.zeros(3)) + lift
        return [_text(header, anchor, f'no feasible {options.hand} grasp', s)]
    radius = float(options.finger_radius)
    start = (0.5 * float(options.max_opening) if options.hand == 'parallel'
             else float(options.max_radius))
    orientation = pose_from_contact(grasp.position, grasp.x_axis, plane.normal).orientation
    closed = grasp.contacts - radius * grasp.closing            # the tip disks' centres
    opened = grasp.position - (start + radius) * grasp.closing
    size = 2.0 * radius if radius > 0.0 else 2.0 * s
    tips = (('gripper_tips', closed, _TIP), ('gripper_open', opened, _TIP_OPEN))
    for ns, centres, color in tips:
        for k, c in enumerate(centres):
            tip = _marker(header, ns, Marker.CYLINDER, (size, size, s), color)
            tip.id = k
            tip.pose.position = _point(c)
            tip.pose.orientation = orientation
            markers.append(tip)
    approach = _marker(header, 'gripper_approach', Marker.LINE_LIST, (0.25 * s, 0.0, 0.0),
                       _NORMAL)
    approach.points = [q for a, b in zip(opened, closed) for q in (_point(a), _point(b))]
    markers.append(approach)
    axes = (grasp.x_axis, np.cross(plane.normal, grasp.x_axis), plane.normal)
    for k, (axis, color) in enumerate(zip(axes, _AXES)):
        arrow = _marker(header, 'gripper_axes', Marker.ARROW, (s, 2.0 * s, 3.0 * s), color)
        arrow.id = k
        arrow.points = [_point(grasp.position), _point(grasp.position + 10.0 * s * axis)]
        markers.append(arrow)
    label = f'{options.hand}: epsilon = {grasp.result.epsilon:.4f}'
    markers.append(_text(header, grasp.position + lift, label, s))
    return markers


def finger_markers(plan: Any, plane: Any, header, *, scale: float = 0.005) -> MarkerArray:
    """
    Make the marker array of an m-finger plan (the module docstring has its layout).

    Parameters
    ----------
    plan : grasp3_core.FingerPlan
        The plan, solved on ``plane.xy`` (candidates and contacts in plane coordinates).
    plane : PlanarPolygon
        The polygon's plane: the outline is drawn, and plane coordinates mapped into the frame.
    header : std_msgs.msg.Header
        Frame and stamp of the input polygon, copied to every marker.
    scale : float
        Arrow shaft diameter [m]; the candidate spheres are ``1.5 scale`` across.

    """
    s = float(scale)
    markers = _start(plane, header, s)
    candidates = _marker(header, 'finger_candidates', Marker.SPHERE_LIST, (1.5 * s,) * 3,
                         _CANDIDATE)
    if plan.candidate_points is not None and len(plan.candidate_points):
        candidates.points = [_point(p) for p in plane.to_space(plan.candidate_points)]
    markers.append(candidates)
    lift = plane.normal * 2.0 * s
    best = plan.best
    if best is None:
        anchor = (plane.points.mean(axis=0) if len(plane.points) else np.zeros(3)) + lift
        markers.append(_text(header, anchor, 'no form closure', s))
        return MarkerArray(markers=markers)
    normals = plane.direction_to_space(best.normals)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    contacts = plane.to_space(best.contacts)
    markers.extend(_arrows(header, 'finger_contacts', contacts, normals, s))
    label = f'{len(contacts)} fingers: epsilon = {best.epsilon:.4f}'
    markers.append(_text(header, contacts.mean(axis=0) + lift, label, s))
    return MarkerArray(markers=markers)


def _flat(xy) -> np.ndarray:
    """Give plate points ``(k, 2)`` as frame points ``(k, 3)`` at z = 0."""
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    return np.column_stack((xy, np.zeros(len(xy))))


def _hole_window(plate, pitch: float, vertices) -> tuple[range, range]:
    """Give the hole columns and rows drawn: all, or a window around the part's vertices."""
    spans = []
    for axis, count in enumerate(plate):
        lo, hi = 0, int(count)
        if hi > MAX_HOLE_MARKERS:
            mid = (float(np.mean(vertices[:, axis])) / pitch if len(vertices)
                   else hi / 2.0)
            lo = min(max(0, int(round(mid)) - MAX_HOLE_MARKERS // 2), hi - MAX_HOLE_MARKERS)
            hi = lo + MAX_HOLE_MARKERS
        spans.append(range(lo, hi))
    return spans[0], spans[1]


def _cylinder(header, ns: str, k: int, centre, radius: float, height: float,
              color: ColorRGBA) -> Marker:
    m = _marker(header, ns, Marker.CYLINDER, (2.0 * radius, 2.0 * radius, height), color)
    m.id = k
    m.pose.position = _point(centre)
    return m


def fixture_markers(plan: Any, header, *, scale: float = 0.005) -> MarkerArray:
    """
    Make the marker array of a fixture search (the module docstring has its layout).

    Parameters
    ----------
    plan : grasp3_core.FixturePlan
        The search's result: its options give the plate (pitch, size, pin and clamp radii);
        its best fixture, if any, is drawn. Plate coordinates: hole ``(i, j)`` at
        ``(i pitch, j pitch)``.
    header : std_msgs.msg.Header
        Frame and stamp: the plate frame (its xy-plane, z = 0), copied to every marker.
    scale : float
        Arrow shaft diameter [m]; the cylinders are ``4 scale`` high, holes ``pin_radius``
        across (at least ``scale``).

    """
    s = float(scale)
    o = plan.options
    pitch = float(o.pitch)
    best = plan.fixtures[0] if plan.fixtures else None
    vertices = np.asarray(best.vertices if best is not None else np.zeros((0, 2)), float)
    clear = Marker()
    clear.header, clear.ns, clear.action = header, '', Marker.DELETEALL
    size = max(s, float(o.pin_radius))
    holes = _marker(header, 'fixture_holes', Marker.POINTS, (size, size, 0.0), _HOLE)
    columns, rows = _hole_window(o.plate, pitch, vertices)
    holes.points = [Point(x=i * pitch, y=j * pitch, z=0.0) for i in columns for j in rows]
    markers = [clear, holes]
    if best is None:
        markers.append(_text(header, (0.0, 0.0, 2.0 * s), 'no fixture', s))
        return MarkerArray(markers=markers)
    h = 4.0 * s
    for k, hole in enumerate(_flat(np.asarray(best.locator_holes) * pitch)):
        markers.append(_cylinder(header, 'fixture_pins', k, hole, float(o.pin_radius), h, _PIN))
    hole = np.asarray(best.clamp_hole, dtype=np.float64) * pitch
    tip = hole + float(best.travel) * np.asarray(best.clamp_direction, dtype=np.float64)
    markers.append(_cylinder(header, 'fixture_clamp', 0, _flat(hole)[0],
                             float(o.clamp_radius), h, _CLAMP))
    markers.append(_cylinder(header, 'fixture_clamp', 1, _flat(tip)[0], float(o.pin_radius),
                             h, _CLAMP))
    part = _marker(header, 'fixture_part', Marker.LINE_STRIP, (0.4 * s, 0.0, 0.0), _OUTLINE)
    part.points = [_point(p) for p in _flat(vertices)] + [_point(_flat(vertices[:1])[0])]
    markers.append(part)
    markers.extend(_arrows(header, 'fixture_normals', _flat(best.contacts),
                           _flat(best.normals), s))
    label = f'{plan.count} fixtures: epsilon = {best.epsilon:.4f}'
    markers.append(_text(header, [*vertices.mean(axis=0), 2.0 * s], label, s))
    return MarkerArray(markers=markers)


def location_markers(view: Any, header, *, scale: float = 0.005) -> MarkerArray:
    """
    Make the marker array of a ``locate_part`` answer: the model over the observation.

    After the ``DELETEALL`` and the observed outline (``polygon``), namespace ``catalogue``:
    the located model's outline (id 0, green; with no part the best candidate's, grey), its
    x axis (id 1, an ``ARROW`` from the model origin, when located) and a text (id 2:
    ``bracket: cost 0.0123``, ``no part fits (best: bracket, cost 0.61)``); then each hand
    with a typed grasp, the markers of :func:`three_finger_parts` and :func:`gripper_parts`
    in namespaces ``<hand>/<namespace>`` (``three-finger/contacts``, ``parallel/gripper_tips``).

    Parameters
    ----------
    view : grasp3_ros.location_conversions.LocationView
        The answer, in the observation's frame.
    header : std_msgs.msg.Header
        Frame and stamp of the observation, copied to every marker.
    scale : float
        Arrow shaft diameter [m]; the other sizes follow it.

    """
    s = float(scale)
    chart = view.chart
    markers = _start(chart, header, s)
    lift = chart.normal * 2.0 * s
    d = view.located.location
    anchor = chart.points.mean(axis=0) if len(chart.points) else np.zeros(3)
    if view.outline is not None:
        color = _LOCATED if view.part else _UNFIT
        model = _marker(header, CATALOGUE_NAMESPACE, Marker.LINE_STRIP, (0.4 * s, 0.0, 0.0),
                        color)
        model.points = [_point(p) for p in view.outline] + [_point(view.outline[0])]
        markers.append(model)
        anchor = view.outline.mean(axis=0)
    if view.origin is not None:
        axis = _marker(header, CATALOGUE_NAMESPACE, Marker.ARROW, (s, 2.0 * s, 3.0 * s),
                       _AXES[0])
        axis.id = 1
        axis.points = [_point(view.origin), _point(view.origin + 10.0 * s * view.x_axis)]
        markers.append(axis)
    score = d['score']
    cost = '' if score is None else f", cost {score['cost']:.4g}"
    if view.part:
        label = f'{view.part}{cost.replace(",", ":", 1)}'
    elif d['candidates']:
        label = f"no part fits (best: {d['candidates'][0]['part']}{cost})"
    else:
        label = 'no part fits'
    text = _text(header, anchor + lift, label, s)
    text.ns, text.id = CATALOGUE_NAMESPACE, 2
    markers.append(text)
    hands: list[tuple[str, list[Marker]]] = []
    if view.three is not None:
        hands.append(('three-finger', three_finger_parts(view.three, header, s)))
    for hand, best, plan in view.grippers:
        hands.append((hand, gripper_parts(best, chart, plan.options, header, s)))
    for hand, parts in hands:
        for m in parts:
            m.ns = f'{hand}/{m.ns}'
        markers.extend(parts)
    return MarkerArray(markers=markers)
