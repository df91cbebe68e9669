"""A mechanism swept through one drive's range: the solved poses, and what a picture of it needs (the
links' joint points, the fixed pivots, the sliders' guides, the traced point). NumPy only."""
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

import numpy

from ._native import JOINT_PRISMATIC, WORLD
from .joint_types import joint_type_info
from .mechanism import Mechanism
from .reports import DebugDraw


def rotate(quaternion: Sequence[float], vector: Sequence[float]) -> numpy.ndarray:
    """`vector` turned by the unit quaternion (x, y, z, w)."""
    q = numpy.asarray(quaternion[:3], dtype=float)
    w = float(quaternion[3])
    v = numpy.asarray(vector, dtype=float)
    c = numpy.cross(q, v)
    return v + 2.0 * w * c + 2.0 * numpy.cross(q, c)


def world_point(poses: numpy.ndarray, body: int, local: Sequence[float]) -> numpy.ndarray:
    """A body-fixed point in the world for one row of body_poses() (the world itself for WORLD)."""
    if body == WORLD:
        return numpy.asarray(local, dtype=float)
    pose = poses[body]
    return pose[:3] + rotate(pose[3:], local)


def parse_drive(text: str) -> Tuple[str, numpy.ndarray]:
    """NAME=FROM:TO:STEP into the name and the drive values (TO included when the steps reach it)."""
    name, equals, span = text.partition("=")
    parts = span.split(":")
    if not equals or not name or len(parts) != 3:
        raise ValueError(f"--drive {text}: expected NAME=FROM:TO:STEP, such as ground_crank=0:360:5")
    try:
        start, stop, step = (float(p) for p in parts)
    except ValueError:
        raise ValueError(f"--drive {text}: FROM, TO and STEP must be numbers") from None
    if step == 0.0 or (stop - start) / step < 0.0:
        raise ValueError(f"--drive {text}: STEP must be non-zero and lead from FROM to TO")
    count = int(numpy.floor((stop - start) / step + 1e-9)) + 1
    return name, start + step * numpy.arange(count)


@dataclass
class Slider:
    """A prismatic joint: its guide on body A (a world line, per pose) and the block on body B."""

    joint: int
    body_a: int
    body_b: int
    anchor_a: Tuple[float, float, float]
    anchor_b: Tuple[float, float, float]
    axis_a: Tuple[float, float, float]


@dataclass
class Sweep:
    """The solved poses of a sweep and the mechanism's drawable structure."""

    drive_name: str
    drive_unit: str
    values: numpy.ndarray
    """Drive values that converged, one per pose."""
    poses: List[numpy.ndarray]
    """body_poses() at each converged value."""
    traced: List[numpy.ndarray]
    """The traced point in the world at each converged value."""
    traced_label: str
    skipped: int
    """Drive values that did not converge (left out of the picture)."""
    body_names: List[str]
    link_points: Dict[int, List[Tuple[float, float, float]]] = field(default_factory=dict)
    """Each moving body's joint anchors, local: the bar or plate drawn for it."""
    fixed_pivots: List[numpy.ndarray] = field(default_factory=list)
    """World points of the joints to the world or to a fixed body."""
    sliders: List[Slider] = field(default_factory=list)
    fixed_bodies: List[int] = field(default_factory=list)
    drawing: Optional[DebugDraw] = None
    """The library's debug-draw data at the first solved pose, the one drawn in full."""


def _structure(m: Mechanism, result: Sweep):
    fixed = {b for b in range(m.body_count) if m.body_definition(b).fixed}
    result.fixed_bodies = sorted(fixed)
    start = m.body_poses()
    for j in range(m.joint_count):
        d = m.joint_definition(j)
        for body, anchor in ((d.body_a, d.anchor_a), (d.body_b, d.anchor_b)):
            if body != WORLD and body not in fixed:
                points = result.link_points.setdefault(body, [])
                if all(numpy.linalg.norm(numpy.subtract(anchor, p)) > 1e-9 for p in points):
                    points.append(anchor)
        grounded = [b for b in (d.body_a, d.body_b) if b == WORLD or b in fixed]
        if grounded and d.type_code != JOINT_PRISMATIC:
            body, anchor = (d.body_a, d.anchor_a) if d.body_a in grounded else (d.body_b, d.anchor_b)
            result.fixed_pivots.append(world_point(start, body, anchor))
        if d.type_code == JOINT_PRISMATIC:
            result.sliders.append(Slider(j, d.body_a, d.body_b, d.anchor_a, d.anchor_b, d.axis_a))


def _default_trace(m: Mechanism, link_points) -> Tuple[int, Tuple[float, float, float]]:
    """The moving body farthest (in joints) from the ground, at the centre of its joint anchors: a
    four-bar's coupler curve, a Delta robot's platform."""
    fixed = {b for b in range(m.body_count) if m.body_definition(b).fixed}
    neighbours: Dict[int, set] = {}
    for j in range(m.joint_count):
        d = m.joint_definition(j)
        neighbours.setdefault(d.body_a, set()).add(d.body_b)
        neighbours.setdefault(d.body_b, set()).add(d.body_a)
    frontier = [WORLD] + sorted(fixed)
    depth = {b: 0 for b in frontier}
    while frontier:
        body = frontier.pop(0)
        for other in sorted(neighbours.get(body, ())):
            if other not in depth:
                depth[other] = depth[body] + 1
                frontier.append(other)
    moving = [b for b in depth if b != WORLD and b not in fixed]
    if not moving:
        raise ValueError("the mechanism has no moving body connected to the ground to trace")
    body = max(moving, key=lambda b: (depth[b], -b))
    points = link_points.get(body, [(0.0, 0.0, 0.0)])
    return body, tuple(numpy.mean(numpy.asarray(points, dtype=float), axis=0))


def sweep(m: Mechanism, drive: str, values: Sequence[float], trace: Optional[Tuple[int, Sequence[float]]] = None) -> Sweep:
    """Drives the joint named `drive` through `values`, solving at each, from the mechanism's pose
    (assembling it first when the first solve cannot close the chain). `trace`: (body, local point),
    else the body farthest from the ground at the centre of its joints."""
    names = [m.joint_name(j) for j in range(m.joint_count)]
    if drive not in names:
        raise ValueError(f"no joint is named '{drive}' (the joints: {', '.join(n or f'joint {j}' for j, n in enumerate(names))})")
    joint = names.index(drive)
    definition = m.joint_definition(joint)
    unit = joint_type_info(definition.type_code).value_unit
    result = Sweep(drive, unit, numpy.zeros(0), [], [], "", 0, [m.body_name(b) or f"body {b}" for b in range(m.body_count)])
    _structure(m, result)
    body, local = trace if trace is not None else _default_trace(m, result.link_points)
    result.traced_label = f"{result.body_names[body]} point ({', '.join(f'{c:g}' for c in local)})"
    solved = []
    for k, value in enumerate(values):
        m.set_drive(joint, float(value))
        report = m.solve()
        if k == 0 and report.termination == "failed":
            m.assemble()
            report = m.solve()
        if not report.converged:
            result.skipped += 1
            continue
        poses = m.body_poses()
        if result.drawing is None:
            result.drawing = m.debug_draw(connectors=False, labels=False)
        solved.append(float(value))
        result.poses.append(poses)
        result.traced.append(world_point(poses, body, local))
    result.values = numpy.asarray(solved)
    return result
