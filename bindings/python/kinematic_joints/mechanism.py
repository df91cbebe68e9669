"""The Pythonic face of the C API: a Mechanism owns its id; a failed call raises KjError."""
import ctypes
import functools
import os
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy

from . import _native as n
from ._native import check, lib
from .definitions import BodyDefinition, JointDefinition
from .reports import AssemblyReport, BodyPose, DebugDraw, JointReadout, SolveReport, ValidationMessage, ValidationReport, VelocityReport, Singularity, native_solve_report

Vector = Sequence[float]


def _vec3(v: Vector) -> n.Vec3:
    x, y, z = (float(c) for c in v)
    return n.Vec3(x, y, z)


def _tuple3(v: n.Vec3) -> Tuple[float, float, float]:
    return (v.x, v.y, v.z)


def _pose(position: Vector, rotation: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> n.Pose:
    x, y, z, w = (float(c) for c in rotation)
    return n.Pose(_vec3(position), n.Quat(x, y, z, w))


def _encode(name: Optional[str]):
    return None if name is None else name.encode("utf-8")


def _decode(text: Optional[bytes]) -> str:
    return "" if text is None else text.decode("utf-8", "replace")


def _changes_active_drives(method):
    """Marks a method that may change which coordinates are driven: the batch plan solve_batch_poses
    keeps with the mechanism is read again after it."""
    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        try:
            return method(self, *args, **kwargs)
        finally:
            self._batch_plan = None
    return wrapper


def _read_active(mechanism_id: int):
    """The active joints and their coordinates as ctypes arrays (at least one entry), and how many."""
    count = ctypes.c_int32()
    check(lib.kj_mechanism_active_joint_count(mechanism_id, ctypes.byref(count)))
    joints = (ctypes.c_int32 * max(1, count.value))()
    coordinates = (ctypes.c_int32 * max(1, count.value))()
    check(lib.kj_mechanism_get_active_joints(mechanism_id, joints, count.value, ctypes.byref(count)))
    check(lib.kj_mechanism_get_active_coordinates(mechanism_id, coordinates, count.value, ctypes.byref(count)))
    return joints, coordinates, count.value


@dataclass
class JointState:
    """A joint's state after the last solve (kj_joint_state)."""

    type: int
    driven: bool
    """An active joint: its drive is a boundary condition of the solve."""
    drive_clamped: bool
    """The drive request lay beyond the joint's limits and was clamped to them."""
    limit_active: bool
    """A passive joint held at one of its limits."""
    value: float
    """deg or mm: the primary coordinate."""
    drive_request: float
    """deg or mm, as set."""
    drive_target: float
    """deg or mm: the request after clamping."""
    coordinates: numpy.ndarray
    """Every free coordinate (1 revolute/prismatic, 2 universal, 3 spherical)."""


class Mechanism:
    """A closed-chain mechanism: rigid bodies and the joints between them, solved exactly.

    Lengths are in mm, angles in degrees, quaternions (x, y, z, w). Bodies and joints are integer
    indices in the order they were added; WORLD (-1) is the world frame. A Mechanism owns its native
    mechanism: close it (or use a with-block) to release it at once, else the garbage collector does.
    Every failed call raises KjError with the library's message and leaves the mechanism unchanged.
    """

    def __init__(self, _adopt: int = 0):
        """An empty mechanism (`_adopt` is for the file readers: the id of one already made)."""
        self.import_notes = ""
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
        """A mechanism from MJCF text, posed at `keyframe` when given; `import_notes` lists what the
        importer could not represent."""
        return cls._from_text(lib.kj_mechanism_import_mjcf, text, _encode(keyframe))

    @classmethod
    def from_urdf(cls, text) -> "Mechanism":
        """A mechanism from URDF text (Drake's <loop_joint> closes loops); see `import_notes`."""
        return cls._from_text(lib.kj_mechanism_import_urdf, text)

    @classmethod
    def from_sdformat(cls, text) -> "Mechanism":
        """A mechanism from SDFormat text, through libsdformat where this build has it; see `import_notes`."""
        return cls._from_text(lib.kj_mechanism_import_sdformat, text)

    @classmethod
    def from_file(cls, path: str, keyframe: Optional[str] = None) -> "Mechanism":
        """Reads a .json, MJCF (.xml, .mjcf), .urdf or .sdf file, the format chosen by its extension."""
        extension = os.path.splitext(path)[1].lower()
        readers = {".json": cls.from_json, ".xml": None, ".mjcf": None, ".urdf": cls.from_urdf, ".sdf": cls.from_sdformat}
        if extension not in readers:
            raise ValueError(f"{path}: unknown format {extension or '(no extension)'}; reads .json, .xml, .mjcf, .urdf, .sdf")
        with open(path, "rb") as f:
            text = f.read()
        if readers[extension] is None:
            return cls.from_mjcf(text, keyframe)
        return readers[extension](text)

    def to_json(self) -> str:
        """The mechanism as kinematic-joints JSON: loading it back solves bit-identically."""
        needed = ctypes.c_size_t(0)
        lib.kj_mechanism_save_json(self._id, None, 0, ctypes.byref(needed))
        buffer = ctypes.create_string_buffer(needed.value)
        check(lib.kj_mechanism_save_json(self._id, buffer, needed, ctypes.byref(needed)))
        return buffer.value.decode("utf-8")

    def save_state(self) -> bytes:
        """The whole variable state (poses, joint values and turns, drives, held limits, targets, the last
        report, the motion history, velocities) as bytes: an undo point or a rewind point."""
        needed = ctypes.c_size_t(0)
        lib.kj_mechanism_save_state(self._id, None, 0, ctypes.byref(needed))
        buffer = ctypes.create_string_buffer(needed.value)
        check(lib.kj_mechanism_save_state(self._id, buffer, needed, ctypes.byref(needed)))
        return buffer.raw[: needed.value]

    @_changes_active_drives
    def restore_state(self, snapshot: bytes) -> None:
        """Puts a save_state snapshot back: later solves are bit-identical to a mechanism's that never left
        it. Another mechanism's, a cut or a damaged snapshot raises KjError and changes nothing."""
        data = bytes(snapshot)
        check(lib.kj_mechanism_restore_state(self._id, data, len(data)))

    # ---- lifetime
    def close(self):
        """Releases the native mechanism now; later calls raise KjError (invalid handle)."""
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
        """The native kj_mechanism_id (for solve_batch and C interop)."""
        return self._id

    # ---- building
    def add_body(self, name: Optional[str] = None, position: Vector = (0, 0, 0), rotation: Sequence[float] = (0, 0, 0, 1),
                 fixed: bool = False) -> int:
        """Adds a body at the given pose (mm, quaternion x, y, z, w); a fixed body is a base that never
        moves. Returns its index."""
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
                  limits: Optional[Tuple[float, float]] = None, value_at_assembly: float = 0.0, lead: float = 0.0,
                  distance: float = 0.0) -> int:
        """Adds a joint of `type` (JOINT_REVOLUTE, JOINT_PRISMATIC, JOINT_SPHERICAL, JOINT_UNIVERSAL,
        JOINT_CYLINDRICAL, JOINT_PLANAR, JOINT_SCREW, JOINT_POINT_ON_LINE, JOINT_POINT_IN_PLANE, JOINT_DISTANCE)
        between body_a (or WORLD) and body_b. A screw's `lead` is mm of slide per turn (signed); a
        distance joint's `distance` is its rod's length in mm (0: as the bodies are posed now). Anchors and axes are in each body's local frame; axis_b
        (0, 0, 0) takes axis_a as the bodies are posed now, except for a universal joint, whose
        second axis it is. The pose the joint is added in reads `value_at_assembly` (deg or mm);
        `limits` is (lower, upper) in the same unit. Returns its index."""
        d = n.JointDef()
        check(lib.kj_joint_def_init(ctypes.byref(d), ctypes.sizeof(d)))
        d.name = _encode(name)
        d.type, d.body_a, d.body_b = int(type), int(body_a), int(body_b)
        d.anchor_a, d.anchor_b, d.axis_a, d.axis_b = _vec3(anchor_a), _vec3(anchor_b), _vec3(axis_a), _vec3(axis_b)
        if limits is not None:
            d.use_limits, d.lower_limit, d.upper_limit = 1, float(limits[0]), float(limits[1])
        d.value_at_assembly = float(value_at_assembly)
        d.lead, d.distance = float(lead), float(distance)
        out = ctypes.c_int32(-1)
        check(lib.kj_mechanism_add_joint(self._id, ctypes.byref(d), ctypes.byref(out)))
        return out.value

    def add_coupling(self, type: int, joint_a: int, joint_b: int, ratio: float = 1.0, offset: float = 0.0,
                     name: Optional[str] = None, coordinate_a: int = -1, coordinate_b: int = -1) -> int:
        """Couples two joints' values exactly: value_b = ratio * value_a + offset, in the joints' units
        (deg or mm). `type` is COUPLING_LINEAR, COUPLING_GEAR (ratio: turns of b per turn of a) or
        COUPLING_RACK_AND_PINION (joint_a the pinion, joint_b the rack, ratio: mm per turn).
        coordinate_a / coordinate_b pick a coordinate of a cylindrical or planar joint (-1: the
        joint's value). Returns its index."""
        d = n.CouplingDef()
        check(lib.kj_coupling_def_init(ctypes.byref(d), ctypes.sizeof(d)))
        d.name = _encode(name)
        d.type, d.joint_a, d.joint_b = int(type), int(joint_a), int(joint_b)
        d.ratio, d.offset = float(ratio), float(offset)
        d.coordinate_a, d.coordinate_b = int(coordinate_a), int(coordinate_b)
        out = ctypes.c_int32(-1)
        check(lib.kj_mechanism_add_coupling(self._id, ctypes.byref(d), ctypes.byref(out)))
        return out.value

    @property
    def coupling_count(self) -> int:
        """How many couplings the mechanism has."""
        out = ctypes.c_int32(0)
        check(lib.kj_mechanism_coupling_count(self._id, ctypes.byref(out)))
        return out.value

    def find_body(self, name: str) -> int:
        """The index of the body named `name`; KjError when there is none."""
        out = ctypes.c_int32(-1)
        check(lib.kj_mechanism_find_body(self._id, _encode(name), ctypes.byref(out)))
        return out.value

    def find_joint(self, name: str) -> int:
        """The index of the joint named `name`; KjError when there is none."""
        out = ctypes.c_int32(-1)
        check(lib.kj_mechanism_find_joint(self._id, _encode(name), ctypes.byref(out)))
        return out.value

    def body_name(self, body: int) -> str:
        """The body's name ("" when it has none)."""
        return self._name(lib.kj_body_get_name, body)

    def joint_name(self, joint: int) -> str:
        """The joint's name ("" when it has none)."""
        return self._name(lib.kj_joint_get_name, joint)

    def _name(self, getter, index: int) -> str:
        needed = ctypes.c_size_t(0)
        getter(self._id, index, None, 0, ctypes.byref(needed))
        buffer = ctypes.create_string_buffer(max(1, needed.value))
        check(getter(self._id, index, buffer, len(buffer), ctypes.byref(needed)))
        return buffer.value.decode("utf-8")

    def body_definition(self, body: int) -> BodyDefinition:
        """The body as it was defined: name, the pose it was added in, fixed."""
        d = n.BodyDef()
        check(lib.kj_body_def_init(ctypes.byref(d), ctypes.sizeof(d)))
        check(lib.kj_mechanism_get_body_def(self._id, body, ctypes.byref(d)))
        q = d.pose.rotation
        return BodyDefinition(_decode(d.name), _tuple3(d.pose.position), (q.x, q.y, q.z, q.w), bool(d.fixed))

    def joint_definition(self, joint: int) -> JointDefinition:
        """The joint as it was defined: type, bodies, local anchors and axes, limits, value at assembly."""
        d = n.JointDef()
        check(lib.kj_joint_def_init(ctypes.byref(d), ctypes.sizeof(d)))
        check(lib.kj_mechanism_get_joint_def(self._id, joint, ctypes.byref(d)))
        type_name = ctypes.c_char_p()
        check(lib.kj_joint_type_name(d.type, ctypes.byref(type_name)))
        limits = (d.lower_limit, d.upper_limit) if d.use_limits else None
        return JointDefinition(_decode(d.name), _decode(type_name.value), d.type, d.body_a, d.body_b, _tuple3(d.anchor_a),
                               _tuple3(d.anchor_b), _tuple3(d.axis_a), _tuple3(d.axis_b), limits, d.value_at_assembly,
                               d.lead, d.distance)

    def set_body_fixed(self, body: int, fixed: bool = True):
        """Makes a body a fixed base (or a moving body again)."""
        check(lib.kj_body_set_fixed(self._id, body, 1 if fixed else 0))

    # ---- drives, limits, settings
    @_changes_active_drives
    def set_drive(self, joint: int, value: float):
        """Drives a revolute (deg) or prismatic (mm) joint to `value` at the next solve."""
        check(lib.kj_joint_set_drive(self._id, joint, float(value)))

    @_changes_active_drives
    def clear_drive(self, joint: int):
        """Makes a driven joint passive again."""
        check(lib.kj_joint_clear_drive(self._id, joint))

    @_changes_active_drives
    def set_drive_values(self, joints: Sequence[int], values: Sequence[float]):
        """Sets several drives in one call (all or none: a bad joint leaves every drive as it was)."""
        if len(joints) != len(values):
            raise ValueError(f"joints and values differ in length ({len(joints)} and {len(values)})")
        count = len(joints)
        check(lib.kj_mechanism_set_drive_values(self._id, (ctypes.c_int32 * count)(*joints),
                                                (ctypes.c_double * count)(*[float(v) for v in values]), count))

    def set_limits(self, joint: int, limits: Optional[Tuple[float, float]]):
        """Limits a revolute (deg) or prismatic (mm) joint to (lower, upper); None removes the limits."""
        lower, upper = limits if limits is not None else (0.0, 0.0)
        check(lib.kj_joint_set_limits(self._id, joint, 1 if limits is not None else 0, float(lower), float(upper)))

    # ---- per coordinate: a cylindrical joint's 0 angle, 1 slide; a planar joint's 0 x, 1 y, 2 angle
    # (set_drive, set_limits and value refuse those joints; on the others coordinate 0 is the value)
    def scalar_coordinate_count(self, joint: int) -> int:
        """How many coordinates of the joint take drives and limits (0 for spherical, universal, ...)."""
        count = ctypes.c_int32()
        check(lib.kj_joint_scalar_coordinate_count(self._id, joint, ctypes.byref(count)))
        return count.value

    @_changes_active_drives
    def set_coordinate_drive(self, joint: int, coordinate: int, value: float):
        """Drives one coordinate of a joint (deg or mm) at the next solve."""
        check(lib.kj_joint_set_coordinate_drive(self._id, joint, coordinate, float(value)))

    @_changes_active_drives
    def clear_coordinate_drive(self, joint: int, coordinate: int):
        """Makes a driven coordinate passive again."""
        check(lib.kj_joint_clear_coordinate_drive(self._id, joint, coordinate))

    def set_coordinate_limits(self, joint: int, coordinate: int, limits: Optional[Tuple[float, float]]):
        """Limits one coordinate of a joint to (lower, upper), deg or mm; None removes the limits."""
        lower, upper = limits if limits is not None else (0.0, 0.0)
        check(lib.kj_joint_set_coordinate_limits(self._id, joint, coordinate, 1 if limits is not None else 0, float(lower),
                                                 float(upper)))

    def coordinate_state(self, joint: int, coordinate: int) -> n.CoordinateState:
        """One coordinate's value, drive and limits (a kj_coordinate_state struct)."""
        s = n.CoordinateState()
        s.struct_size = ctypes.sizeof(s)
        check(lib.kj_joint_get_coordinate_state(self._id, joint, coordinate, ctypes.byref(s)))
        return s

    @property
    def settings(self) -> n.SolverSettings:
        """The solver settings (a kj_solver_settings struct); assign one back to change them."""
        s = n.SolverSettings()
        check(lib.kj_solver_settings_init(ctypes.byref(s), ctypes.sizeof(s)))
        check(lib.kj_mechanism_get_solver_settings(self._id, ctypes.byref(s)))
        return s

    @settings.setter
    def settings(self, s: n.SolverSettings):
        check(lib.kj_mechanism_set_solver_settings(self._id, ctypes.byref(s)))

    def configure(self, **fields):
        """Changes solver settings by name, e.g. configure(tolerance_mm=1e-9, max_iterations=20)."""
        s = self.settings
        names = [name for name, _ in n.SolverSettings._fields_ if not name.startswith("_") and name not in ("struct_size", "internal_cookie")]
        for key, value in fields.items():
            if key not in names:
                raise AttributeError(f"no solver setting named {key!r}; the settings are {', '.join(names)}")
            setattr(s, key, value)
        self.settings = s

    # ---- solving
    def solve(self) -> SolveReport:
        """Moves every passive body so that every joint and drive holds, from the current pose, on its
        assembly branch. Not converging is a result (see SolveReport), not an error."""
        r = native_solve_report()
        check(lib.kj_mechanism_solve(self._id, ctypes.byref(r)))
        return SolveReport.from_native(r)

    def assemble(self, max_starts: Optional[int] = None, max_iterations: Optional[int] = None,
                 work_budget: Optional[float] = None) -> AssemblyReport:
        """Closes the loops from a pose far from closed (an imported tree with open loop joints), on
        the branch the limits allow; set the drives first. A one-off call, not one per step. The
        search's budget, where given: starting points per group (1 .. 4096, default 256), iterations
        per start (1 .. 1000, default 200), multiply-adds in all (1e3 .. 5e10, default 5e9)."""
        r = n.AssemblyReport()
        r.struct_size = ctypes.sizeof(r)
        if max_starts is None and max_iterations is None and work_budget is None:
            check(lib.kj_mechanism_assemble(self._id, ctypes.byref(r)))
            return AssemblyReport.from_native(r)
        settings = n.AssemblySettings()
        check(lib.kj_assembly_settings_init(ctypes.byref(settings), ctypes.sizeof(settings)))
        if max_starts is not None:
            settings.max_starts = int(max_starts)
        if max_iterations is not None:
            settings.max_iterations = int(max_iterations)
        if work_budget is not None:
            settings.work_budget = float(work_budget)
        check(lib.kj_mechanism_assemble_with_settings(self._id, ctypes.byref(settings), ctypes.byref(r)))
        return AssemblyReport.from_native(r)

    def last_report(self) -> SolveReport:
        """The report of the last solve."""
        r = native_solve_report()
        check(lib.kj_mechanism_get_solve_report(self._id, ctypes.byref(r)))
        return SolveReport.from_native(r)

    # ---- state
    @property
    def body_count(self) -> int:
        """Bodies in the mechanism (the world not counted)."""
        out = ctypes.c_int32()
        check(lib.kj_mechanism_body_count(self._id, ctypes.byref(out)))
        return out.value

    @property
    def joint_count(self) -> int:
        """Joints in the mechanism."""
        out = ctypes.c_int32()
        check(lib.kj_mechanism_joint_count(self._id, ctypes.byref(out)))
        return out.value

    def body_pose(self, body: int) -> BodyPose:
        """One body's current pose."""
        p = n.Pose()
        check(lib.kj_body_get_pose(self._id, body, ctypes.byref(p)))
        return BodyPose(_tuple3(p.position), (p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w))

    def set_body_pose(self, body: int, position: Vector, rotation: Sequence[float] = (0, 0, 0, 1)):
        """Places a body (a starting guess for a solve, or a pose to assemble from)."""
        p = _pose(position, rotation)
        check(lib.kj_body_set_pose(self._id, body, ctypes.byref(p)))

    def body_poses(self) -> numpy.ndarray:
        """Every body's pose in one call: a (body_count, 7) float64 array of rows [x, y, z, qx, qy, qz, qw]."""
        count = self.body_count
        poses = numpy.zeros((count, 7))
        out = ctypes.c_int32()
        check(lib.kj_mechanism_get_body_poses(self._id, poses.ctypes.data_as(ctypes.c_void_p), count, ctypes.byref(out)))
        return poses

    def solve_velocities(self, drive_rates: Sequence[float]) -> VelocityReport:
        """The velocities of the solved pose for the active coordinates' rates (deg/s or mm/s each, in
        the order of active_joints()); read them with body_velocities(), joint_rate() and
        point_velocity() until the mechanism changes."""
        rates = numpy.ascontiguousarray(drive_rates, dtype=numpy.float64).reshape(-1)
        r = n.VelocityReport()
        r.struct_size = ctypes.sizeof(r)
        check(lib.kj_mechanism_solve_velocities(self._id, rates.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), rates.size,
                                                ctypes.byref(r)))
        return VelocityReport.from_native(r)

    def body_velocities(self) -> numpy.ndarray:
        """Every body's twist: a (body_count, 6) float64 array of rows [vx, vy, vz, wx, wy, wz], the
        origin's velocity in mm/s and the angular velocity in deg/s, world frame."""
        count = self.body_count
        twists = numpy.zeros((count, 6))
        out = ctypes.c_int32()
        check(lib.kj_mechanism_get_body_velocities(self._id, twists.ctypes.data_as(ctypes.c_void_p), count, ctypes.byref(out)))
        return twists

    def point_velocity(self, body: int, local_point: Sequence[float]) -> numpy.ndarray:
        """The velocity (mm/s, world) of a point given in the body's frame (mm)."""
        out = n.Vec3()
        check(lib.kj_body_get_point_velocity(self._id, body, n.Vec3(*local_point), ctypes.byref(out)))
        return numpy.array([out.x, out.y, out.z])

    def solve_accelerations(self, drive_accelerations: Sequence[float]) -> VelocityReport:
        """The accelerations of the solved pose at the velocities solve_velocities() left, for the
        active coordinates' accelerations (deg/s^2 or mm/s^2 each, in the order of active_joints());
        read them with body_accelerations(), joint_acceleration() and point_acceleration() until the
        mechanism or its velocities change. The report's residual is in mm/s^2."""
        accelerations = numpy.ascontiguousarray(drive_accelerations, dtype=numpy.float64).reshape(-1)
        r = n.VelocityReport()
        r.struct_size = ctypes.sizeof(r)
        check(lib.kj_mechanism_solve_accelerations(self._id, accelerations.ctypes.data_as(ctypes.POINTER(ctypes.c_double)),
                                                   accelerations.size, ctypes.byref(r)))
        return VelocityReport.from_native(r)

    def body_accelerations(self) -> numpy.ndarray:
        """Every body's acceleration: a (body_count, 6) float64 array of rows [ax, ay, az, alpha_x,
        alpha_y, alpha_z], the origin's in mm/s^2 and the angular one in deg/s^2, world frame."""
        count = self.body_count
        accelerations = numpy.zeros((count, 6))
        out = ctypes.c_int32()
        check(lib.kj_mechanism_get_body_accelerations(self._id, accelerations.ctypes.data_as(ctypes.c_void_p), count, ctypes.byref(out)))
        return accelerations

    def point_acceleration(self, body: int, local_point: Sequence[float]) -> numpy.ndarray:
        """The acceleration (mm/s^2, world) of a point given in the body's frame (mm)."""
        out = n.Vec3()
        check(lib.kj_body_get_point_acceleration(self._id, body, n.Vec3(*local_point), ctypes.byref(out)))
        return numpy.array([out.x, out.y, out.z])

    def joint_acceleration(self, joint: int, coordinate: Optional[int] = None) -> float:
        """A drivable joint's value acceleration (deg/s^2 or mm/s^2), or one scalar coordinate's."""
        out = ctypes.c_double()
        if coordinate is None:
            check(lib.kj_joint_get_acceleration(self._id, joint, ctypes.byref(out)))
        else:
            check(lib.kj_joint_get_coordinate_acceleration(self._id, joint, coordinate, ctypes.byref(out)))
        return out.value

    def singularity(self, body: int, local_point: Sequence[float] = (0.0, 0.0, 0.0), with_orientation: bool = False) -> Singularity:
        """Both singularity measures at the solved pose, the inverse one for the point (mm, the body's
        frame) or with_orientation for the body's pose, and what takes part in each."""
        r = n.SingularityReport()
        r.struct_size = ctypes.sizeof(r)
        check(lib.kj_mechanism_get_singularity(self._id, body, n.Vec3(*local_point), 1 if with_orientation else 0, ctypes.byref(r)))
        return Singularity.from_native(r)

    def joint_readouts(self) -> list:
        """Every joint at the current pose, in joint order: world anchors and axes, its own residual,
        its coordinates and limits (JointReadout)."""
        count = ctypes.c_int32()
        check(lib.kj_mechanism_get_joint_readouts(self._id, None, 0, ctypes.byref(count)))
        array = (n.JointReadout * max(count.value, 1))()
        array[0].struct_size = ctypes.sizeof(n.JointReadout)
        check(lib.kj_mechanism_get_joint_readouts(self._id, array, count.value, ctypes.byref(count)))
        return [JointReadout.from_native(array[k]) for k in range(count.value)]

    def debug_draw(self, connectors: bool = True, labels: bool = True, symbol_mm: float = 0.0) -> DebugDraw:
        """What to draw of the mechanism at its pose: each joint's axis, symbol, limits, anchors, its
        connectors to its bodies and its value; gaps where joints are open; targets (DebugDraw)."""
        flags = (0 if connectors else 1) | (0 if labels else 2)
        counts = [ctypes.c_int32() for _ in range(3)]
        check(lib.kj_mechanism_debug_draw(self._id, flags, symbol_mm, None, 0, ctypes.byref(counts[0]), None, 0,
                                          ctypes.byref(counts[1]), None, 0, ctypes.byref(counts[2])))
        segments = (n.DrawSegment * max(counts[0].value, 1))()
        points = (n.DrawPoint * max(counts[1].value, 1))()
        texts = (n.DrawLabel * max(counts[2].value, 1))()
        check(lib.kj_mechanism_debug_draw(self._id, flags, symbol_mm, segments, counts[0].value, ctypes.byref(counts[0]), points,
                                          counts[1].value, ctypes.byref(counts[1]), texts, counts[2].value, ctypes.byref(counts[2])))
        return DebugDraw.from_native(segments[:counts[0].value], points[:counts[1].value], texts[:counts[2].value])

    def drive_jacobian(self, body: int, local_point: Optional[Sequence[float]] = None) -> numpy.ndarray:
        """Per active coordinate (a column), the body's velocity for a unit rate of it alone: a (6, n)
        array (origin velocity mm/s, angular velocity deg/s), or with `local_point` (mm, the body's
        frame) that point's velocity, (3, n)."""
        columns = ctypes.c_int32()
        check(lib.kj_mechanism_get_body_jacobian(self._id, body, None, 0, ctypes.byref(columns)))
        rows = 6 if local_point is None else 3
        out = numpy.zeros((rows, columns.value))
        data = out.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        if local_point is None:
            check(lib.kj_mechanism_get_body_jacobian(self._id, body, data, out.size, ctypes.byref(columns)))
        else:
            check(lib.kj_mechanism_get_point_jacobian(self._id, body, n.Vec3(*local_point), data, out.size, ctypes.byref(columns)))
        return out

    def drive_rates_for_point_velocity(self, body: int, local_point: Sequence[float], velocity: Sequence[float]) -> Tuple[numpy.ndarray, bool]:
        """The active coordinates' rates that give the point (mm, the body's frame) the world velocity
        (mm/s), and whether they do (least squares when not; the least norm when several do)."""
        rates = numpy.zeros(len(self.active_joints()))
        reachable = ctypes.c_int32()
        check(lib.kj_mechanism_drive_rates_for_point_velocity(self._id, body, n.Vec3(*local_point), n.Vec3(*velocity),
                                                              rates.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), rates.size,
                                                              ctypes.byref(reachable)))
        return rates, bool(reachable.value)

    def joint_rate(self, joint: int, coordinate: Optional[int] = None) -> float:
        """A drivable joint's value rate (deg/s or mm/s), or one scalar coordinate's."""
        out = ctypes.c_double()
        if coordinate is None:
            check(lib.kj_joint_get_rate(self._id, joint, ctypes.byref(out)))
        else:
            check(lib.kj_joint_get_coordinate_rate(self._id, joint, coordinate, ctypes.byref(out)))
        return out.value

    def joint_value(self, joint: int) -> float:
        """A joint's primary coordinate: deg (revolute, continuous across turns) or mm (prismatic)."""
        out = ctypes.c_double()
        check(lib.kj_joint_get_value(self._id, joint, ctypes.byref(out)))
        return out.value

    def joint_values(self) -> numpy.ndarray:
        """Every joint's primary coordinate in one call: a (joint_count,) float64 array, deg or mm."""
        count = self.joint_count
        values = numpy.zeros(count)
        out = ctypes.c_int32()
        check(lib.kj_mechanism_get_joint_values(self._id, values.ctypes.data_as(ctypes.c_void_p), count, ctypes.byref(out)))
        return values

    def joint_coordinates(self, joint: int) -> numpy.ndarray:
        """Every free coordinate of a joint as a float64 array, as many as the joint's type leaves
        free (1 for a revolute joint up to 5 for a point-in-plane or distance joint), deg or mm each."""
        count = ctypes.c_int32()
        check(lib.kj_joint_get_coordinates(self._id, joint, None, 0, ctypes.byref(count)))
        buffer = (ctypes.c_double * count.value)()
        check(lib.kj_joint_get_coordinates(self._id, joint, buffer, count.value, ctypes.byref(count)))
        return numpy.array(buffer[: count.value])

    def joint_state(self, joint: int) -> JointState:
        """A joint's state: driven, clamped, at a limit, its value and coordinates."""
        s = n.JointState()
        s.struct_size = ctypes.sizeof(s)
        check(lib.kj_joint_get_state(self._id, joint, ctypes.byref(s)))
        return JointState(s.type, bool(s.driven), bool(s.drive_clamped), bool(s.limit_active), s.value, s.drive_request,
                          s.drive_target, numpy.array(s.coordinates[: s.coordinate_count]))

    # ---- validation
    def validate(self) -> ValidationReport:
        """Counts, loops, the Grubler estimate, the true mobility and redundancy, and messages
        (warnings and errors with the bodies and joints they concern)."""
        r = n.ValidationReport()
        r.struct_size = ctypes.sizeof(r)
        status = lib.kj_mechanism_validate(self._id, ctypes.byref(r))
        if status != n.ERROR_VALIDATION:  # configuration errors are the report's error_count and messages
            check(status)
        report = ValidationReport(r.body_count, r.moving_body_count, r.joint_count, r.drive_count, r.loop_count, r.grubler_dof,
                                  r.mobility, r.redundant_constraints, r.undriven_dof, r.error_count, r.warning_count)
        for i in range(r.message_count):
            m = n.Message()
            m.struct_size = ctypes.sizeof(m)
            check(lib.kj_mechanism_get_message(self._id, i, ctypes.byref(m)))
            text = self._name(lib.kj_mechanism_get_message_text, i)  # the whole sentence; m.text is cut at 255 bytes
            report.messages.append(ValidationMessage(m.code, n.SEVERITIES.get(m.severity, str(m.severity)), m.body, m.joint, text))
        return report

    # ---- inverse mode
    def active_joints(self) -> List[int]:
        """The driven joints, one entry per driven coordinate (values first, in index order): the unknowns of the
        inverse queries."""
        joints, _, count = _read_active(self._id)
        return list(joints[:count])

    def active_coordinates(self) -> List[int]:
        """The coordinate of each active_joints entry (a joint driven on two coordinates is listed twice)."""
        _, coordinates, count = _read_active(self._id)
        return list(coordinates[:count])

    def solve_inverse(self, link: int, local_point: Vector, world_target: Vector) -> Tuple[numpy.ndarray, bool]:
        """The active joints' values (a float64 array, in active_joints() order) that bring the point
        `local_point` of `link` to `world_target`, and whether it is reachable (else the closest
        pose's values). The mechanism is left as it was."""
        count = len(self.active_joints())
        values = numpy.zeros(max(1, count))
        reachable = ctypes.c_int32()
        check(lib.kj_mechanism_solve_inverse(self._id, link, _vec3(local_point), _vec3(world_target),
                                             values.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), count, ctypes.byref(reachable)))
        return values[:count], bool(reachable.value)

    def drive_to_position(self, link: int, local_point: Vector, world_target: Vector) -> bool:
        """Like solve_inverse, then sets the drives and solves there; returns whether it was reachable."""
        reachable = ctypes.c_int32()
        check(lib.kj_mechanism_drive_to_position(self._id, link, _vec3(local_point), _vec3(world_target), ctypes.byref(reachable)))
        return bool(reachable.value)

    def set_target(self, link: int, local_point: Vector, world_target: Vector, rotation: Optional[Sequence[float]] = None):
        """Tracks a target at every solve: the point of `link` to `world_target` (and the link's
        orientation to `rotation`, a quaternion, when given); the drives become outputs."""
        if rotation is None:
            check(lib.kj_mechanism_set_target(self._id, link, _vec3(local_point), _vec3(world_target)))
        else:
            pose = _pose(world_target, rotation)
            check(lib.kj_mechanism_set_target_pose(self._id, link, _vec3(local_point), ctypes.byref(pose)))

    def clear_target(self, link: int):
        """Stops tracking the link's target."""
        check(lib.kj_mechanism_clear_target(self._id, link))


def solve_batch(mechanisms: Sequence[Mechanism], threads: int = 0) -> List[SolveReport]:
    """Solves every mechanism once across the library's worker pool (threads=0: all cores),
    bit-identical to solving each alone; each mechanism at most once."""
    count = len(mechanisms)
    ids = (ctypes.c_uint64 * max(1, count))(*[m.id for m in mechanisms])
    reports = (n.SolveReport * max(1, count))()
    reports[0].struct_size = ctypes.sizeof(n.SolveReport)  # the array's stride
    check(lib.kj_solve_batch(ids, count, int(threads), reports))
    return [SolveReport.from_native(reports[i]) for i in range(count)]


def _active_plan(m: Mechanism):
    """The active joints (a ctypes array), their coordinates, and whether every one takes the one-call
    setter; kept with the mechanism until one of its methods changes which coordinates are driven."""
    plan = m.__dict__.get("_batch_plan")
    if plan is None:
        plan = m._batch_plan = _read_active_plan(m)
    return plan


def _read_active_plan(m: Mechanism):
    joints, coordinates, count = _read_active(m.id)
    # Joints are only ever added, so a joint's coordinate count is kept with the mechanism.
    counts = m.__dict__.setdefault("_coordinate_counts", {})
    for joint in joints[:count]:
        if joint not in counts:
            counts[joint] = m.scalar_coordinate_count(joint)
    single = all(counts[joint] <= 1 for joint in joints[:count])
    return joints, list(joints[:count]), list(coordinates[:count]), single


def _set_active_drives(m: Mechanism, address: int, values: numpy.ndarray, plan):
    # A joint with one scalar coordinate takes its drive through the one-call setter; a cylindrical or
    # planar joint's coordinates are driven one by one (the setter refuses those joints).
    native_joints, joints, coordinates, single = plan
    if single:
        check(lib.kj_mechanism_set_drive_values(m.id, native_joints, ctypes.cast(address, ctypes.POINTER(ctypes.c_double)), len(joints)))
        return
    counts = m.__dict__["_coordinate_counts"]
    for joint, coordinate, value in zip(joints, coordinates, values):
        if counts[joint] <= 1:
            check(lib.kj_joint_set_drive(m.id, joint, float(value)))
        else:
            check(lib.kj_joint_set_coordinate_drive(m.id, joint, coordinate, float(value)))


def solve_batch_poses(mechanisms: Sequence[Mechanism], drives, threads: int = 0) -> Tuple[numpy.ndarray, numpy.ndarray]:
    """Drives many mechanisms and solves them in one batch: `drives` is a (len(mechanisms), A) array
    whose row m holds mechanism m's active coordinates' values (deg or mm, in its active_joints()
    order); every mechanism must have A active coordinates and the same number of bodies B. Returns
    the poses as one (len(mechanisms), B, 7) float64 array of rows [x, y, z, qx, qy, qz, qw] and a
    (len(mechanisms),) bool array of which converged. The solves are those of solve_batch (bit-identical
    to solving each alone). Shapes, counts and values are checked before any mechanism is touched: a
    ValueError leaves every mechanism as it was. Which coordinates are active is read once and kept
    with each mechanism until its own methods (set_drive, clear_drive, set_drive_values, the
    coordinate drives, restore_state) change them: drive a mechanism through those, not through its id."""
    values = numpy.ascontiguousarray(drives, dtype=numpy.float64)
    count = len(mechanisms)
    if values.ndim != 2 or values.shape[0] != count:
        raise ValueError(f"drives must be a ({count}, active coordinates) array, not of shape {values.shape}")
    if not numpy.isfinite(values).all() or (numpy.abs(values) > 1e9).any():
        raise ValueError("drives must be finite, within +-1e9")
    bodies = mechanisms[0].body_count if count else 0
    plans = []
    for index, m in enumerate(mechanisms):
        plan = _active_plan(m)
        if len(plan[1]) != values.shape[1]:
            raise ValueError(f"mechanism {index} has {len(plan[1])} active coordinates, the drives' rows {values.shape[1]}")
        if m.body_count != bodies:
            raise ValueError(f"mechanism {index} has {m.body_count} bodies, mechanism 0 {bodies}: the poses are one array")
        plans.append(plan)
    # Rows by address: numpy's .ctypes of a row per mechanism would cost more than the call it feeds.
    values_at, row_bytes = values.ctypes.data, values.strides[0]
    for index, (m, plan) in enumerate(zip(mechanisms, plans)):
        _set_active_drives(m, values_at + index * row_bytes, values[index], plan)
    ids = (ctypes.c_uint64 * max(1, count))(*[m.id for m in mechanisms])
    reports = (n.SolveReport * max(1, count))()
    reports[0].struct_size = ctypes.sizeof(n.SolveReport)  # the array's stride
    check(lib.kj_solve_batch(ids, count, int(threads), reports))
    poses = numpy.zeros((count, bodies, 7))
    poses_at, pose_bytes = poses.ctypes.data, poses.strides[0]
    written = ctypes.c_int32()
    for index, m in enumerate(mechanisms):
        check(lib.kj_mechanism_get_body_poses(m.id, ctypes.c_void_p(poses_at + index * pose_bytes), bodies, ctypes.byref(written)))
    converged = numpy.array([bool(reports[i].converged) for i in range(count)], dtype=bool)
    return poses, converged
