"""The Pythonic face of the C API: a Mechanism owns its id; failed calls raise KjError."""
import ctypes
import os
from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

from . import _native as n
from ._native import check, lib

Vector = Sequence[float]


def _vec3(v: Vector) -> n.Vec3:
    x, y, z = (float(c) for c in v)
    return n.Vec3(x, y, z)


def _pose(position: Vector, rotation: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> n.Pose:
    x, y, z, w = (float(c) for c in rotation)
    return n.Pose(_vec3(position), n.Quat(x, y, z, w))


def _encode(name: Optional[str]):
    return None if name is None else name.encode("utf-8")


@dataclass
class BodyPose:
    position: Tuple[float, float, float]  # mm
    rotation: Tuple[float, float, float, float]  # quaternion x, y, z, w


@dataclass
class SolveReport:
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

    @classmethod
    def from_native(cls, r: n.SolveReport) -> "SolveReport":
        return cls(bool(r.converged), n.TERMINATIONS.get(r.termination, str(r.termination)), r.iterations, r.factorizations,
                   r.substeps, r.active_limit_count, r.clamped_drive_count, r.worst_joint, r.residual_mm,
                   r.structural_residual_mm, r.drive_residual_mm, r.solve_time_ms, r.singularity_measure, bool(r.reachable),
                   r.target_count, r.target_distance_mm)


@dataclass
class AssemblyReport:
    closed: bool
    group_count: int
    open_group_count: int
    starts: int
    iterations: int
    unsearched_group_count: int
    residual_mm: float

    @classmethod
    def from_native(cls, r: n.AssemblyReport) -> "AssemblyReport":
        return cls(bool(r.closed), r.group_count, r.open_group_count, r.starts, r.iterations, r.unsearched_group_count,
                   r.residual_mm)


@dataclass
class ValidationMessage:
    code: int
    severity: str
    body: int
    joint: int
    text: str


@dataclass
class ValidationReport:
    body_count: int
    moving_body_count: int
    joint_count: int
    drive_count: int
    loop_count: int
    grubler_dof: int
    mobility: int
    redundant_constraints: int
    undriven_dof: int
    error_count: int
    warning_count: int
    messages: List[ValidationMessage] = field(default_factory=list)


class Mechanism:
    """A closed-chain mechanism. Lengths in mm, angles in degrees, quaternions (x, y, z, w)."""

    def __init__(self, _adopt: int = 0):
        if _adopt:
            self._id = _adopt
            return
        handle = ctypes.c_uint64(0)
        check(lib.kj_mechanism_create(ctypes.byref(handle)))
        self._id = handle.value

    # ---- files (docs/file-format.md)
    @classmethod
    def _from_text(cls, reader, text, *extra) -> "Mechanism":
        data = text.encode("utf-8") if isinstance(text, str) else bytes(text)
        handle = ctypes.c_uint64(0)
        message = ctypes.create_string_buffer(4096)
        check(reader(data, len(data), *extra, ctypes.byref(handle), message, len(message)))
        mechanism = cls(_adopt=handle.value)
        mechanism.import_notes = message.value.decode("utf-8")
        return mechanism

    @classmethod
    def from_json(cls, text) -> "Mechanism":
        """A mechanism from kinematic-joints JSON text (str or bytes)."""
        return cls._from_text(lib.kj_mechanism_load_json, text)

    @classmethod
    def from_mjcf(cls, text, keyframe: Optional[str] = None) -> "Mechanism":
        """A mechanism from MJCF text; `import_notes` lists what could not be represented."""
        return cls._from_text(lib.kj_mechanism_import_mjcf, text, _encode(keyframe))

    @classmethod
    def from_urdf(cls, text) -> "Mechanism":
        return cls._from_text(lib.kj_mechanism_import_urdf, text)

    @classmethod
    def from_sdformat(cls, text) -> "Mechanism":
        return cls._from_text(lib.kj_mechanism_import_sdformat, text)

    @classmethod
    def from_file(cls, path: str, keyframe: Optional[str] = None) -> "Mechanism":
        """Reads .json, MJCF (.xml, .mjcf), .urdf or .sdf by its extension."""
        text = open(path, "rb").read()
        extension = os.path.splitext(path)[1].lower()
        if extension == ".json":
            return cls.from_json(text)
        if extension in (".xml", ".mjcf"):
            return cls.from_mjcf(text, keyframe)
        if extension == ".urdf":
            return cls.from_urdf(text)
        if extension == ".sdf":
            return cls.from_sdformat(text)
        raise ValueError(f"{path}: unknown format (.json, .xml, .mjcf, .urdf, .sdf)")

    def to_json(self) -> str:
        needed = ctypes.c_size_t(0)
        lib.kj_mechanism_save_json(self._id, None, 0, ctypes.byref(needed))
        buffer = ctypes.create_string_buffer(needed.value)
        check(lib.kj_mechanism_save_json(self._id, buffer, needed, ctypes.byref(needed)))
        return buffer.value.decode("utf-8")

    # Lifetime: explicit close(), a with-block, or the garbage collector.
    def close(self):
        if self._id:
            lib.kj_mechanism_destroy(self._id)
            self._id = 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    @property
    def id(self) -> int:
        return self._id

    # ---- building
    def add_body(self, name: Optional[str] = None, position: Vector = (0, 0, 0), rotation: Sequence[float] = (0, 0, 0, 1),
                 fixed: bool = False) -> int:
        d = n.BodyDef()
        check(lib.kj_body_def_init(ctypes.byref(d), ctypes.sizeof(d)))
        d.name = _encode(name)
        d.pose = _pose(position, rotation)
        d.fixed = 1 if fixed else 0
        out = ctypes.c_int32(-1)
        check(lib.kj_mechanism_add_body(self._id, ctypes.byref(d), ctypes.byref(out)))
        return out.value

    def add_joint(self, type: int, body_a: int, body_b: int, anchor_a: Vector = (0, 0, 0), anchor_b: Vector = (0, 0, 0),
                  axis_a: Vector = (0, 0, 1), axis_b: Vector = (0, 0, 0), name: Optional[str] = None,
                  limits: Optional[Tuple[float, float]] = None, value_at_assembly: float = 0.0) -> int:
        d = n.JointDef()
        check(lib.kj_joint_def_init(ctypes.byref(d), ctypes.sizeof(d)))
        d.name = _encode(name)
        d.type, d.body_a, d.body_b = int(type), int(body_a), int(body_b)
        d.anchor_a, d.anchor_b, d.axis_a, d.axis_b = _vec3(anchor_a), _vec3(anchor_b), _vec3(axis_a), _vec3(axis_b)
        if limits is not None:
            d.use_limits, d.lower_limit, d.upper_limit = 1, float(limits[0]), float(limits[1])
        d.value_at_assembly = float(value_at_assembly)
        out = ctypes.c_int32(-1)
        check(lib.kj_mechanism_add_joint(self._id, ctypes.byref(d), ctypes.byref(out)))
        return out.value

    def find_body(self, name: str) -> int:
        out = ctypes.c_int32(-1)
        check(lib.kj_mechanism_find_body(self._id, _encode(name), ctypes.byref(out)))
        return out.value

    def body_name(self, body: int) -> str:
        return self._name(lib.kj_body_get_name, body)

    def joint_name(self, joint: int) -> str:
        return self._name(lib.kj_joint_get_name, joint)

    def _name(self, getter, index: int) -> str:
        needed = ctypes.c_size_t(0)
        getter(self._id, index, None, 0, ctypes.byref(needed))
        buffer = ctypes.create_string_buffer(max(1, needed.value))
        check(getter(self._id, index, buffer, len(buffer), ctypes.byref(needed)))
        return buffer.value.decode("utf-8")

    def set_body_fixed(self, body: int, fixed: bool = True):
        check(lib.kj_body_set_fixed(self._id, body, 1 if fixed else 0))

    def find_joint(self, name: str) -> int:
        out = ctypes.c_int32(-1)
        check(lib.kj_mechanism_find_joint(self._id, _encode(name), ctypes.byref(out)))
        return out.value

    # ---- drives, limits, settings
    def set_drive(self, joint: int, value: float):
        check(lib.kj_joint_set_drive(self._id, joint, float(value)))

    def clear_drive(self, joint: int):
        check(lib.kj_joint_clear_drive(self._id, joint))

    def set_drive_values(self, joints: Sequence[int], values: Sequence[float]):
        if len(joints) != len(values):
            raise ValueError("joints and values differ in length")
        count = len(joints)
        check(lib.kj_mechanism_set_drive_values(self._id, (ctypes.c_int32 * count)(*joints), (ctypes.c_double * count)(*values), count))

    def set_limits(self, joint: int, limits: Optional[Tuple[float, float]]):
        lower, upper = limits if limits is not None else (0.0, 0.0)
        check(lib.kj_joint_set_limits(self._id, joint, 1 if limits is not None else 0, float(lower), float(upper)))

    @property
    def settings(self) -> n.SolverSettings:
        s = n.SolverSettings()
        check(lib.kj_mechanism_get_solver_settings(self._id, ctypes.byref(s)))
        return s

    @settings.setter
    def settings(self, s: n.SolverSettings):
        check(lib.kj_mechanism_set_solver_settings(self._id, ctypes.byref(s)))

    def configure(self, **fields):
        """Change solver settings by name, e.g. configure(tolerance_mm=1e-9, max_iterations=20)."""
        s = self.settings
        for key, value in fields.items():
            if not hasattr(s, key) or key.startswith("_") or key in ("struct_size", "internal_cookie"):
                raise AttributeError(f"no solver setting named {key!r}")
            setattr(s, key, value)
        self.settings = s

    # ---- solving
    def solve(self) -> SolveReport:
        r = n.SolveReport()
        check(lib.kj_mechanism_solve(self._id, ctypes.byref(r)))
        return SolveReport.from_native(r)

    def assemble(self) -> AssemblyReport:
        """Closes the loops from a pose far from closed, on the branch the limits allow (set drives first)."""
        r = n.AssemblyReport()
        check(lib.kj_mechanism_assemble(self._id, ctypes.byref(r)))
        return AssemblyReport.from_native(r)

    def last_report(self) -> SolveReport:
        r = n.SolveReport()
        check(lib.kj_mechanism_get_solve_report(self._id, ctypes.byref(r)))
        return SolveReport.from_native(r)

    # ---- state
    @property
    def body_count(self) -> int:
        out = ctypes.c_int32()
        check(lib.kj_mechanism_body_count(self._id, ctypes.byref(out)))
        return out.value

    @property
    def joint_count(self) -> int:
        out = ctypes.c_int32()
        check(lib.kj_mechanism_joint_count(self._id, ctypes.byref(out)))
        return out.value

    def body_pose(self, body: int) -> BodyPose:
        p = n.Pose()
        check(lib.kj_body_get_pose(self._id, body, ctypes.byref(p)))
        return BodyPose((p.position.x, p.position.y, p.position.z), (p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w))

    def set_body_pose(self, body: int, position: Vector, rotation: Sequence[float] = (0, 0, 0, 1)):
        p = _pose(position, rotation)
        check(lib.kj_body_set_pose(self._id, body, ctypes.byref(p)))

    def body_poses(self):
        """All poses in one call: a numpy (count, 7) array [x y z qx qy qz qw] when numpy is there, else a list of BodyPose."""
        count = self.body_count
        buffer = (n.Pose * count)()
        out = ctypes.c_int32()
        check(lib.kj_mechanism_get_body_poses(self._id, buffer, count, ctypes.byref(out)))
        try:
            import numpy
        except ImportError:
            return [BodyPose((p.position.x, p.position.y, p.position.z), (p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w))
                    for p in buffer]
        return numpy.ctypeslib.as_array(ctypes.cast(buffer, ctypes.POINTER(ctypes.c_double)), shape=(count, 7)).copy()

    def joint_value(self, joint: int) -> float:
        out = ctypes.c_double()
        check(lib.kj_joint_get_value(self._id, joint, ctypes.byref(out)))
        return out.value

    def joint_values(self) -> List[float]:
        count = self.joint_count
        buffer = (ctypes.c_double * count)()
        out = ctypes.c_int32()
        check(lib.kj_mechanism_get_joint_values(self._id, buffer, count, ctypes.byref(out)))
        return list(buffer)

    def joint_coordinates(self, joint: int) -> List[float]:
        buffer = (ctypes.c_double * 3)()
        out = ctypes.c_int32()
        check(lib.kj_joint_get_coordinates(self._id, joint, buffer, 3, ctypes.byref(out)))
        return list(buffer[: out.value])

    def joint_state(self, joint: int) -> n.JointState:
        s = n.JointState()
        check(lib.kj_joint_get_state(self._id, joint, ctypes.byref(s)))
        return s

    # ---- validation
    def validate(self) -> ValidationReport:
        r = n.ValidationReport()
        check(lib.kj_mechanism_validate(self._id, ctypes.byref(r)))
        report = ValidationReport(r.body_count, r.moving_body_count, r.joint_count, r.drive_count, r.loop_count, r.grubler_dof,
                                  r.mobility, r.redundant_constraints, r.undriven_dof, r.error_count, r.warning_count)
        for i in range(r.message_count):
            m = n.Message()
            check(lib.kj_mechanism_get_message(self._id, i, ctypes.byref(m)))
            report.messages.append(ValidationMessage(m.code, n.SEVERITIES.get(m.severity, str(m.severity)), m.body, m.joint,
                                                     m.text.decode("utf-8", "replace")))
        return report

    # ---- inverse mode
    def active_joints(self) -> List[int]:
        count = ctypes.c_int32()
        check(lib.kj_mechanism_active_joint_count(self._id, ctypes.byref(count)))
        buffer = (ctypes.c_int32 * max(1, count.value))()
        check(lib.kj_mechanism_get_active_joints(self._id, buffer, count.value, ctypes.byref(count)))
        return list(buffer[: count.value])

    def solve_inverse(self, link: int, local_point: Vector, world_target: Vector) -> Tuple[List[float], bool]:
        """The active joints' values for the target, and whether it is reachable; the mechanism is left as it was."""
        count = len(self.active_joints())
        buffer = (ctypes.c_double * max(1, count))()
        reachable = ctypes.c_int32()
        check(lib.kj_mechanism_solve_inverse(self._id, link, _vec3(local_point), _vec3(world_target), buffer, count,
                                             ctypes.byref(reachable)))
        return list(buffer[:count]), bool(reachable.value)

    def drive_to_position(self, link: int, local_point: Vector, world_target: Vector) -> bool:
        reachable = ctypes.c_int32()
        check(lib.kj_mechanism_drive_to_position(self._id, link, _vec3(local_point), _vec3(world_target), ctypes.byref(reachable)))
        return bool(reachable.value)

    def set_target(self, link: int, local_point: Vector, world_target: Vector, rotation: Optional[Sequence[float]] = None):
        if rotation is None:
            check(lib.kj_mechanism_set_target(self._id, link, _vec3(local_point), _vec3(world_target)))
        else:
            pose = _pose(world_target, rotation)
            check(lib.kj_mechanism_set_target_pose(self._id, link, _vec3(local_point), ctypes.byref(pose)))

    def clear_target(self, link: int):
        check(lib.kj_mechanism_clear_target(self._id, link))


def solve_batch(mechanisms: Sequence[Mechanism], threads: int = 0) -> List[SolveReport]:
    """Solves every mechanism once across the library's worker pool (threads=0: all cores);
    bit-identical to solving each alone."""
    count = len(mechanisms)
    ids = (ctypes.c_uint64 * max(1, count))(*[m.id for m in mechanisms])
    reports = (n.SolveReport * max(1, count))()
    check(lib.kj_solve_batch(ids, count, int(threads), reports))
    return [SolveReport.from_native(reports[i]) for i in range(count)]
