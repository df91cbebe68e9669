"""What solving, assembling and validating report: plain dataclasses copied from the C structs."""
import ctypes
from dataclasses import dataclass, field
from typing import List, Tuple

import numpy

from . import _native as n
from ._native import lib


@dataclass
class BodyPose:
    """A body's pose in the world."""

    position: Tuple[float, float, float]
    """Origin of the body's frame, mm."""
    rotation: Tuple[float, float, float, float]
    """Unit quaternion (x, y, z, w) from the body's frame to the world's."""


@dataclass
class SolveReport:
    """The outcome of one solve (kj_solve_report).

    `converged` is the one flag to check: every joint and drive met within the tolerance. Otherwise
    `termination` says why ("unreachable": drives that cannot all be met, the closest pose held with the
    chain intact; "singular"; "failed"; "budget spent": max_iterations or max_substeps ran out while
    the solve was still closing in). Residuals come by unit: `structural_position_mm` and
    `structural_angle_deg` measure how far the joints are from holding, `drive_position_mm` and
    `drive_angle_deg` how far the drives are from their targets; `residual_mm` is the largest of all
    with angles scaled by the length scale, the solver's own measure.
    """

    converged: bool
    termination: str
    iterations: int
    factorizations: int
    substeps: int
    active_limit_count: int
    clamped_drive_count: int
    worst_joint: int
    residual_mm: float
    structural_residual_mm: float
    drive_residual_mm: float
    solve_time_ms: float
    singularity_measure: float
    reachable: bool
    target_count: int
    target_distance_mm: float
    structural_position_mm: float
    structural_angle_deg: float
    drive_position_mm: float
    drive_angle_deg: float
    constraint_singularity: float  # the smallest singular value of the rows' Jacobian, estimated; -1 not measured

    @classmethod
    def from_native(cls, r: n.SolveReport) -> "SolveReport":
        """Copies a ctypes kj_solve_report (written at today's size) into a SolveReport."""
        return cls(bool(r.converged), lib.kj_termination_string(r.termination).decode(), r.iterations, r.factorizations,
                   r.substeps, r.active_limit_count, r.clamped_drive_count, r.worst_joint, r.residual_mm,
                   r.structural_residual_mm, r.drive_residual_mm, r.solve_time_ms, r.singularity_measure, bool(r.reachable),
                   r.target_count, r.target_distance_mm, r.structural_position_mm, r.structural_angle_deg, r.drive_position_mm,
                   r.drive_angle_deg, r.constraint_singularity)


def native_solve_report() -> n.SolveReport:
    """An empty kj_solve_report that asks the library for every field this binding knows."""
    report = n.SolveReport()
    report.struct_size = ctypes.sizeof(report)
    return report


@dataclass
class AssemblyReport:
    """The outcome of Mechanism.assemble() (kj_assembly_report)."""

    closed: bool
    """Every loop closed within the limits, and the solve that followed converged."""
    group_count: int
    """Independent groups of moving bodies (each leg of a walker, each finger)."""
    open_group_count: int
    """Groups no start could close: left where they were."""
    starts: int
    iterations: int
    unsearched_group_count: int
    residual_mm: float
    """Largest loop error after assembly, before the finishing solve."""

    @classmethod
    def from_native(cls, r: n.AssemblyReport) -> "AssemblyReport":
        """Copies a ctypes kj_assembly_report."""
        return cls(bool(r.closed), r.group_count, r.open_group_count, r.starts, r.iterations, r.unsearched_group_count,
                   r.residual_mm)


@dataclass
class ValidationMessage:
    """One finding of validation: its KJ_MESSAGE_* code, "info"/"warning"/"error", the body and joint
    it concerns (-1: none) and the sentence."""

    code: int
    severity: str
    body: int
    joint: int
    text: str


@dataclass
class ValidationReport:
    """Counts, mobility and messages of Mechanism.validate() (kj_validation_report)."""

    body_count: int
    moving_body_count: int
    joint_count: int
    drive_count: int
    loop_count: int
    grubler_dof: int
    """The Grubler-Kutzbach estimate of the degrees of freedom."""
    mobility: int
    """The true mobility, from the rank of the constraint Jacobian."""
    redundant_constraints: int
    undriven_dof: int
    error_count: int
    warning_count: int
    messages: List[ValidationMessage] = field(default_factory=list)


@dataclass
class VelocityReport:
    """The outcome of one velocity solve (kj_velocity_report).

    `met`: every rate is met with every joint, coupling and held limit. Otherwise the joints and held
    limits hold and the drives give: `residual` (mm/s) says by how much, `limited_count` how many
    active coordinates were asked to move past a limit they are held at.
    """

    met: bool
    limited_count: int
    refinements: int
    factorized: bool
    residual: float

    @staticmethod
    def from_native(r) -> "VelocityReport":
        return VelocityReport(bool(r.met), r.limited_count, r.refinements, bool(r.factorized), r.residual)


@dataclass
class Singularity:
    """How near the solved pose is to a singularity (kj_mechanism_get_singularity, docs/motion.md).

    `constraint_measure`: the smallest singular value of the rows' Jacobian in scaled units, 0 where
    the drives stop determining the passive coordinates; `constraint_joints` and `constraint_bodies`
    move along that direction, largest first. `inverse_measure`: the drives' hold on the point (or the
    body's pose), 0 where they lose it; `inverse_drives` the active coordinates (indices in
    active_joints() order) whose rates the point no longer sees. `factorized`: the call made the
    factorization it measured.
    """

    constraint_measure: float
    inverse_measure: float
    constraint_joints: list
    constraint_bodies: list
    inverse_drives: list
    factorized: bool

    @classmethod
    def from_native(cls, r: n.SingularityReport) -> "Singularity":
        """Copies a ctypes kj_singularity_report; the lists hold the listed indices (at most 8 each)."""
        def listed(array, count):
            return [array[k] for k in range(min(count, 8))]
        return cls(r.constraint_measure, r.inverse_measure, listed(r.constraint_joints, r.constraint_joint_count),
                   listed(r.constraint_bodies, r.constraint_body_count), listed(r.inverse_drives, r.inverse_drive_count),
                   bool(r.factorized))


COORDINATE_LIMITED, COORDINATE_DRIVEN, COORDINATE_CLAMPED, COORDINATE_HELD = 1, 2, 4, 8


@dataclass
class JointReadout:
    """One joint at the current pose, world frame (kj_mechanism_get_joint_readouts, docs/editor.md).

    Anchors in mm, axes unit; `residual_mm` and `residual_deg` how far the joint's own rows miss;
    `axes_angle_deg` between the two axes (90 for a universal joint that holds); `open` whether it misses
    by more than the solver's tolerance; `coordinates` all its
    free coordinates (deg or mm). Per scalar coordinate (drives and limits act on them): `values`
    (continuous across turns), `lower`, `upper`, the distances `to_lower` and `to_upper` (inf without
    limits) and `flags` (COORDINATE_* bits).
    """

    type: int
    anchor_a: tuple
    anchor_b: tuple
    axis_a: tuple
    axis_b: tuple
    residual_mm: float
    residual_deg: float
    axes_angle_deg: float
    open: bool
    coordinates: list
    values: list
    lower: list
    upper: list
    to_lower: list
    to_upper: list
    flags: list

    @classmethod
    def from_native(cls, r: n.JointReadout) -> "JointReadout":
        def vec(v):
            return (v.x, v.y, v.z)
        k = r.scalar_count
        return cls(r.type, vec(r.anchor_a), vec(r.anchor_b), vec(r.axis_a), vec(r.axis_b), r.residual_mm, r.residual_deg,
                   r.axes_angle_deg, bool(r.open), list(r.coordinates[:r.coordinate_count]), list(r.scalar_value[:k]), list(r.lower_limit[:k]),
                   list(r.upper_limit[:k]), list(r.to_lower[:k]), list(r.to_upper[:k]), list(r.scalar_flags[:k]))


# What a drawn element depicts and how it stands (kj.h's KJ_DRAW_* and KJ_STYLE_*, docs/editor.md).
DRAW_AXIS, DRAW_SYMBOL, DRAW_LIMIT, DRAW_CONNECTOR, DRAW_GAP, DRAW_TARGET, DRAW_TARGET_LINE, DRAW_ANCHOR, DRAW_VALUE = range(1, 10)
STYLE_BODY_A, STYLE_BODY_B, STYLE_NEAR_LIMIT, STYLE_OPEN, STYLE_UNREACHABLE, STYLE_DRIVEN = 1, 2, 4, 8, 16, 32


@dataclass
class DrawLabel:
    at: tuple
    kind: int
    style: int
    joint: int
    body: int
    text: str


@dataclass
class DebugDraw:
    """What to draw of the mechanism at its pose (kj_mechanism_debug_draw), world mm: `segments` an
    (n, 2, 3) array of ends, with per segment its `segment_kind` (DRAW_*), `segment_style` (STYLE_*
    bits), `segment_joint` and `segment_body` (-1: none); `points` (m, 3) with the same four; `labels`."""

    segments: numpy.ndarray
    segment_kind: numpy.ndarray
    segment_style: numpy.ndarray
    segment_joint: numpy.ndarray
    segment_body: numpy.ndarray
    points: numpy.ndarray
    point_kind: numpy.ndarray
    point_style: numpy.ndarray
    point_joint: numpy.ndarray
    point_body: numpy.ndarray
    labels: List[DrawLabel]

    @classmethod
    def from_native(cls, segments, points, labels) -> "DebugDraw":
        def vec(v):
            return (v.x, v.y, v.z)

        def column(items, name):
            return numpy.asarray([getattr(item, name) for item in items], dtype=numpy.int32)
        ends = numpy.asarray([[vec(getattr(s, "from")), vec(s.to)] for s in segments], dtype=float).reshape(-1, 2, 3)
        at = numpy.asarray([vec(p.at) for p in points], dtype=float).reshape(-1, 3)
        return cls(ends, column(segments, "kind"), column(segments, "style"), column(segments, "joint"), column(segments, "body"),
                   at, column(points, "kind"), column(points, "style"), column(points, "joint"), column(points, "body"),
                   [DrawLabel(vec(l.at), l.kind, l.style, l.joint, l.body, l.text.decode("ascii")) for l in labels])
