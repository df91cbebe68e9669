"""ctypes mirror of include/kinematic_joints/kj.h: structs, constants and function prototypes."""
import ctypes
import ctypes.util
import os
from ctypes import POINTER, Structure, c_char, c_char_p, c_double, c_int32, c_size_t, c_uint32, c_uint64, c_void_p

ABI_VERSION = 4
VERSION_NUMBER = 100  # 0.1.0

OK = 0
ERROR_VALIDATION = 15  # kj_mechanism_validate found configuration errors: the report has them
WORLD = -1
MESSAGE_TEXT_CAPACITY = 256

JOINT_REVOLUTE, JOINT_PRISMATIC, JOINT_SPHERICAL, JOINT_UNIVERSAL = 0, 1, 2, 3
JOINT_CYLINDRICAL, JOINT_PLANAR, JOINT_SCREW, JOINT_POINT_ON_LINE, JOINT_POINT_IN_PLANE, JOINT_DISTANCE = 4, 5, 6, 7, 8, 9
COUPLING_LINEAR, COUPLING_GEAR, COUPLING_RACK_AND_PINION = 0, 1, 2
SEVERITIES = {0: "info", 1: "warning", 2: "error"}


class Vec3(Structure):
    _fields_ = [("x", c_double), ("y", c_double), ("z", c_double)]


class Quat(Structure):
    _fields_ = [("x", c_double), ("y", c_double), ("z", c_double), ("w", c_double)]


class Pose(Structure):
    _fields_ = [("position", Vec3), ("rotation", Quat)]


class BodyDef(Structure):
    _fields_ = [("struct_size", c_uint32), ("internal_cookie", c_uint32), ("name", c_char_p), ("pose", Pose),
                ("fixed", c_int32), ("_reserved", c_int32)]


class JointDef(Structure):
    _fields_ = [("struct_size", c_uint32), ("internal_cookie", c_uint32), ("name", c_char_p), ("type", c_int32),
                ("body_a", c_int32), ("body_b", c_int32), ("use_limits", c_int32), ("anchor_a", Vec3), ("anchor_b", Vec3),
                ("axis_a", Vec3), ("axis_b", Vec3), ("lower_limit", c_double), ("upper_limit", c_double),
                ("value_at_assembly", c_double), ("lead", c_double), ("distance", c_double)]


class CouplingDef(Structure):
    _fields_ = [("struct_size", c_uint32), ("internal_cookie", c_uint32), ("name", c_char_p), ("type", c_int32),
                ("joint_a", c_int32), ("joint_b", c_int32), ("_reserved", c_int32), ("ratio", c_double), ("offset", c_double),
                ("coordinate_a", c_int32), ("coordinate_b", c_int32)]


class SolverSettings(Structure):
    _fields_ = [("struct_size", c_uint32), ("internal_cookie", c_uint32), ("max_iterations", c_int32),
                ("max_substeps", c_int32), ("damping", c_double), ("tolerance_mm", c_double), ("length_scale_mm", c_double),
                ("max_drive_step_deg", c_double), ("max_drive_step_mm", c_double), ("use_dense_backend", c_int32),
                ("linear_backend", c_int32)]


class SolveReport(Structure):
    _fields_ = [("struct_size", c_uint32), ("converged", c_int32), ("termination", c_int32), ("iterations", c_int32),
                ("factorizations", c_int32), ("substeps", c_int32), ("active_limit_count", c_int32),
                ("clamped_drive_count", c_int32), ("worst_joint", c_int32), ("_reserved", c_int32), ("residual_mm", c_double),
                ("structural_residual_mm", c_double), ("drive_residual_mm", c_double), ("solve_time_ms", c_double),
                ("singularity_measure", c_double), ("reachable", c_int32), ("target_count", c_int32),
                ("target_distance_mm", c_double), ("structural_position_mm", c_double), ("structural_angle_deg", c_double),
                ("drive_position_mm", c_double), ("drive_angle_deg", c_double), ("constraint_singularity", c_double)]


class AssemblyReport(Structure):
    _fields_ = [("struct_size", c_uint32), ("closed", c_int32), ("group_count", c_int32), ("open_group_count", c_int32),
                ("starts", c_int32), ("iterations", c_int32), ("unsearched_group_count", c_int32), ("_reserved", c_int32),
                ("residual_mm", c_double)]


class AssemblySettings(Structure):
    _fields_ = [("struct_size", c_uint32), ("internal_cookie", c_uint32), ("max_starts", c_int32), ("max_iterations", c_int32),
                ("work_budget", c_double)]


class JointState(Structure):
    _fields_ = [("struct_size", c_uint32), ("type", c_int32), ("driven", c_int32), ("drive_clamped", c_int32),
                ("limit_active", c_int32), ("coordinate_count", c_int32), ("value", c_double), ("drive_request", c_double),
                ("drive_target", c_double), ("coordinates", c_double * 3)]


class CoordinateState(Structure):
    _fields_ = [("struct_size", c_uint32), ("is_angle", c_int32), ("driven", c_int32), ("drive_clamped", c_int32),
                ("limit_active", c_int32), ("use_limits", c_int32), ("value", c_double), ("drive_request", c_double),
                ("drive_target", c_double), ("lower_limit", c_double), ("upper_limit", c_double)]


class JointTypeInfo(Structure):
    _fields_ = [("struct_size", c_uint32), ("type", c_int32), ("name", c_char_p), ("structural_rows", c_int32),
                ("coordinate_count", c_int32), ("scalar_coordinate_count", c_int32), ("value_coordinate", c_int32),
                ("value_unit", c_int32), ("value_wraps", c_int32), ("axis_a_use", c_int32), ("axis_b_use", c_int32),
                ("axes_perpendicular", c_int32), ("_reserved", c_int32), ("coordinate_names", c_char_p * 5),
                ("coordinate_units", c_int32 * 5), ("_reserved2", c_int32)]


class ValidationReport(Structure):
    _fields_ = [("struct_size", c_uint32), ("body_count", c_int32), ("moving_body_count", c_int32), ("joint_count", c_int32),
                ("drive_count", c_int32), ("loop_count", c_int32), ("grubler_dof", c_int32), ("mobility", c_int32),
                ("redundant_constraints", c_int32), ("undriven_dof", c_int32), ("message_count", c_int32),
                ("error_count", c_int32), ("warning_count", c_int32), ("_reserved", c_int32)]


class Message(Structure):
    _fields_ = [("struct_size", c_uint32), ("code", c_int32), ("severity", c_int32), ("body", c_int32), ("joint", c_int32),
                ("_reserved", c_int32), ("text", c_char * MESSAGE_TEXT_CAPACITY)]


class Twist(Structure):
    _fields_ = [("linear", Vec3), ("angular", Vec3)]


class VelocityReport(Structure):
    _fields_ = [("struct_size", c_uint32), ("met", c_int32), ("limited_count", c_int32), ("refinements", c_int32),
                ("factorized", c_int32), ("_reserved", c_int32), ("residual", c_double)]


class SingularityReport(Structure):
    _fields_ = [("struct_size", c_uint32), ("factorized", c_int32), ("constraint_measure", c_double), ("inverse_measure", c_double),
                ("constraint_joint_count", c_int32), ("constraint_body_count", c_int32), ("inverse_drive_count", c_int32),
                ("_reserved", c_int32), ("constraint_joints", c_int32 * 8), ("constraint_bodies", c_int32 * 8),
                ("inverse_drives", c_int32 * 8)]


READOUT_SCALARS = 3
MAX_JOINT_COORDINATES = 5


class JointReadout(Structure):
    _fields_ = [("struct_size", c_uint32), ("type", c_int32), ("coordinate_count", c_int32), ("scalar_count", c_int32),
                ("scalar_flags", c_int32 * READOUT_SCALARS), ("open", c_int32), ("anchor_a", Vec3), ("anchor_b", Vec3),
                ("axis_a", Vec3), ("axis_b", Vec3), ("residual_mm", c_double), ("residual_deg", c_double),
                ("axes_angle_deg", c_double), ("coordinates", c_double * MAX_JOINT_COORDINATES),
                ("scalar_value", c_double * READOUT_SCALARS), ("lower_limit", c_double * READOUT_SCALARS),
                ("upper_limit", c_double * READOUT_SCALARS), ("to_lower", c_double * READOUT_SCALARS),
                ("to_upper", c_double * READOUT_SCALARS)]


DRAW_LABEL_BYTES = 32


class DrawSegment(Structure):
    _fields_ = [("from", Vec3), ("to", Vec3), ("kind", c_int32), ("style", c_int32), ("joint", c_int32), ("body", c_int32)]


class DrawPoint(Structure):
    _fields_ = [("at", Vec3), ("kind", c_int32), ("style", c_int32), ("joint", c_int32), ("body", c_int32)]


class DrawLabel(Structure):
    _fields_ = [("at", Vec3), ("kind", c_int32), ("style", c_int32), ("joint", c_int32), ("body", c_int32),
                ("text", c_char * DRAW_LABEL_BYTES)]


STRUCTS = {"kj_vec3": Vec3, "kj_quat": Quat, "kj_pose": Pose, "kj_body_def": BodyDef, "kj_joint_def": JointDef, "kj_coupling_def": CouplingDef,
           "kj_solver_settings": SolverSettings, "kj_solve_report": SolveReport, "kj_assembly_report": AssemblyReport, "kj_assembly_settings": AssemblySettings, "kj_joint_state": JointState, "kj_coordinate_state": CoordinateState,
           "kj_validation_report": ValidationReport, "kj_message": Message, "kj_joint_type_info": JointTypeInfo,
           "kj_twist": Twist, "kj_velocity_report": VelocityReport,
           "kj_singularity_report": SingularityReport, "kj_joint_readout": JointReadout,
           "kj_draw_segment": DrawSegment, "kj_draw_point": DrawPoint, "kj_draw_label": DrawLabel}

_id = c_uint64
_i32p = POINTER(c_int32)
_PROTOTYPES = {
    "kj_version_number": (c_int32, []),
    "kj_version_string": (c_char_p, []),
    "kj_check_abi": (c_int32, [c_int32]),
    "kj_status_string": (c_char_p, [c_int32]),
    "kj_last_error_message": (c_char_p, []),
    "kj_mechanism_create": (c_int32, [POINTER(_id)]),
    "kj_mechanism_destroy": (c_int32, [_id]),
    "kj_body_def_init": (c_int32, [POINTER(BodyDef), c_uint32]),
    "kj_mechanism_add_body": (c_int32, [_id, POINTER(BodyDef), _i32p]),
    "kj_mechanism_find_body": (c_int32, [_id, c_char_p, _i32p]),
    "kj_joint_def_init": (c_int32, [POINTER(JointDef), c_uint32]),
    "kj_mechanism_add_joint": (c_int32, [_id, POINTER(JointDef), _i32p]),
    "kj_mechanism_find_joint": (c_int32, [_id, c_char_p, _i32p]),
    "kj_coupling_def_init": (c_int32, [POINTER(CouplingDef), c_uint32]),
    "kj_mechanism_add_coupling": (c_int32, [_id, POINTER(CouplingDef), _i32p]),
    "kj_mechanism_coupling_count": (c_int32, [_id, _i32p]),
    "kj_mechanism_get_coupling_def": (c_int32, [_id, c_int32, POINTER(CouplingDef)]),
    "kj_coupling_type_name": (c_int32, [c_int32, POINTER(c_char_p)]),
    "kj_joint_set_drive": (c_int32, [_id, c_int32, c_double]),
    "kj_joint_clear_drive": (c_int32, [_id, c_int32]),
    "kj_mechanism_set_drive_values": (c_int32, [_id, _i32p, POINTER(c_double), c_int32]),
    "kj_joint_set_limits": (c_int32, [_id, c_int32, c_int32, c_double, c_double]),
    "kj_joint_scalar_coordinate_count": (c_int32, [_id, c_int32, _i32p]),
    "kj_joint_set_coordinate_drive": (c_int32, [_id, c_int32, c_int32, c_double]),
    "kj_joint_clear_coordinate_drive": (c_int32, [_id, c_int32, c_int32]),
    "kj_joint_set_coordinate_limits": (c_int32, [_id, c_int32, c_int32, c_int32, c_double, c_double]),
    "kj_joint_get_coordinate_state": (c_int32, [_id, c_int32, c_int32, POINTER(CoordinateState)]),
    "kj_mechanism_get_active_coordinates": (c_int32, [_id, _i32p, c_int32, _i32p]),
    "kj_solver_settings_init": (c_int32, [POINTER(SolverSettings), c_uint32]),
    "kj_mechanism_set_solver_settings": (c_int32, [_id, POINTER(SolverSettings)]),
    "kj_mechanism_get_solver_settings": (c_int32, [_id, POINTER(SolverSettings)]),
    "kj_mechanism_solve": (c_int32, [_id, POINTER(SolveReport)]),
    "kj_mechanism_get_solve_report": (c_int32, [_id, POINTER(SolveReport)]),
    "kj_mechanism_assemble": (c_int32, [_id, POINTER(AssemblyReport)]),
    "kj_assembly_settings_init": (c_int32, [POINTER(AssemblySettings), c_uint32]),
    "kj_mechanism_assemble_with_settings": (c_int32, [_id, POINTER(AssemblySettings), POINTER(AssemblyReport)]),
    "kj_mechanism_body_count": (c_int32, [_id, _i32p]),
    "kj_mechanism_joint_count": (c_int32, [_id, _i32p]),
    "kj_body_get_pose": (c_int32, [_id, c_int32, POINTER(Pose)]),
    "kj_body_set_pose": (c_int32, [_id, c_int32, POINTER(Pose)]),
    "kj_mechanism_get_body_poses": (c_int32, [_id, c_void_p, c_int32, _i32p]),
    "kj_joint_get_value": (c_int32, [_id, c_int32, POINTER(c_double)]),
    "kj_joint_get_coordinates": (c_int32, [_id, c_int32, POINTER(c_double), c_int32, _i32p]),
    "kj_mechanism_get_joint_values": (c_int32, [_id, c_void_p, c_int32, _i32p]),
    "kj_joint_get_state": (c_int32, [_id, c_int32, POINTER(JointState)]),
    "kj_mechanism_validate": (c_int32, [_id, POINTER(ValidationReport)]),
    "kj_mechanism_get_message": (c_int32, [_id, c_int32, POINTER(Message)]),
    "kj_mechanism_active_joint_count": (c_int32, [_id, _i32p]),
    "kj_mechanism_get_active_joints": (c_int32, [_id, _i32p, c_int32, _i32p]),
    "kj_mechanism_solve_inverse": (c_int32, [_id, c_int32, Vec3, Vec3, POINTER(c_double), c_int32, _i32p]),
    "kj_mechanism_drive_to_position": (c_int32, [_id, c_int32, Vec3, Vec3, _i32p]),
    "kj_mechanism_set_target": (c_int32, [_id, c_int32, Vec3, Vec3]),
    "kj_mechanism_set_target_pose": (c_int32, [_id, c_int32, Vec3, POINTER(Pose)]),
    "kj_mechanism_clear_target": (c_int32, [_id, c_int32]),
    "kj_solve_batch": (c_int32, [POINTER(_id), c_int32, c_int32, POINTER(SolveReport)]),
    "kj_shutdown": (c_int32, []),
    "kj_body_get_name": (c_int32, [_id, c_int32, c_char_p, c_size_t, POINTER(c_size_t)]),
    "kj_joint_get_name": (c_int32, [_id, c_int32, c_char_p, c_size_t, POINTER(c_size_t)]),
    "kj_body_set_fixed": (c_int32, [_id, c_int32, c_int32]),
    "kj_mechanism_load_json": (c_int32, [c_char_p, c_size_t, POINTER(_id), c_char_p, c_size_t]),
    "kj_mechanism_save_json": (c_int32, [_id, c_char_p, c_size_t, POINTER(c_size_t)]),
    "kj_mechanism_save_state": (c_int32, [_id, c_void_p, c_size_t, POINTER(c_size_t)]),
    "kj_mechanism_restore_state": (c_int32, [_id, c_char_p, c_size_t]),
    "kj_mechanism_import_mjcf": (c_int32, [c_char_p, c_size_t, c_char_p, POINTER(_id), c_char_p, c_size_t]),
    "kj_mechanism_import_urdf": (c_int32, [c_char_p, c_size_t, POINTER(_id), c_char_p, c_size_t]),
    "kj_mechanism_import_sdformat": (c_int32, [c_char_p, c_size_t, POINTER(_id), c_char_p, c_size_t]),
    "kj_joint_type_name": (c_int32, [c_int32, POINTER(c_char_p)]),
    "kj_joint_type_get_info": (c_int32, [c_int32, POINTER(JointTypeInfo)]),
    "kj_mechanism_get_body_def": (c_int32, [_id, c_int32, POINTER(BodyDef)]),
    "kj_mechanism_get_joint_def": (c_int32, [_id, c_int32, POINTER(JointDef)]),
    "kj_termination_string": (c_char_p, [c_int32]),
    "kj_mechanism_get_message_text": (c_int32, [_id, c_int32, c_char_p, c_size_t, POINTER(c_size_t)]),
    "kj_mechanism_solve_velocities": (c_int32, [_id, POINTER(c_double), c_int32, POINTER(VelocityReport)]),
    "kj_body_get_velocity": (c_int32, [_id, c_int32, POINTER(Twist)]),
    "kj_mechanism_get_body_velocities": (c_int32, [_id, c_void_p, c_int32, _i32p]),
    "kj_body_get_point_velocity": (c_int32, [_id, c_int32, Vec3, POINTER(Vec3)]),
    "kj_joint_get_rate": (c_int32, [_id, c_int32, POINTER(c_double)]),
    "kj_joint_get_coordinate_rate": (c_int32, [_id, c_int32, c_int32, POINTER(c_double)]),
    "kj_mechanism_solve_accelerations": (c_int32, [_id, POINTER(c_double), c_int32, POINTER(VelocityReport)]),
    "kj_body_get_acceleration": (c_int32, [_id, c_int32, POINTER(Twist)]),
    "kj_mechanism_get_body_accelerations": (c_int32, [_id, c_void_p, c_int32, _i32p]),
    "kj_body_get_point_acceleration": (c_int32, [_id, c_int32, Vec3, POINTER(Vec3)]),
    "kj_joint_get_acceleration": (c_int32, [_id, c_int32, POINTER(c_double)]),
    "kj_joint_get_coordinate_acceleration": (c_int32, [_id, c_int32, c_int32, POINTER(c_double)]),
    "kj_mechanism_get_singularity": (c_int32, [_id, c_int32, Vec3, c_int32, POINTER(SingularityReport)]),
    "kj_mechanism_get_joint_readouts": (c_int32, [_id, c_void_p, c_int32, _i32p]),
    "kj_mechanism_debug_draw": (c_int32, [_id, c_int32, c_double, c_void_p, c_int32, _i32p, c_void_p, c_int32, _i32p, c_void_p,
                                          c_int32, _i32p]),
    "kj_mechanism_get_body_jacobian": (c_int32, [_id, c_int32, POINTER(c_double), c_int32, _i32p]),
    "kj_mechanism_get_point_jacobian": (c_int32, [_id, c_int32, Vec3, POINTER(c_double), c_int32, _i32p]),
    "kj_mechanism_drive_rates_for_point_velocity": (c_int32, [_id, c_int32, Vec3, Vec3, POINTER(c_double), c_int32, _i32p]),
}


class KjError(RuntimeError):
    """A failed kinematic-joints call: `status` is the kj_status, the text is the library's message."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status


_LIBRARY_FILES = ("libkinematic_joints.so.0", "libkinematic_joints.so", "libkinematic_joints.dylib", "kinematic_joints.dll")


def _candidates():
    """Where the library may be, in order: KINEMATIC_JOINTS_LIBRARY, inside this package (a wheel
    carries it there), the directory `cmake --install` put it in, then the system loader's path."""
    env = os.environ.get("KINEMATIC_JOINTS_LIBRARY")
    if env:
        yield env
    here = os.path.dirname(os.path.abspath(__file__))
    directories = [here]
    try:
        from ._install_location import LIBRARY_DIRECTORY  # written by cmake --install

        directories.append(os.path.normpath(os.path.join(here, LIBRARY_DIRECTORY)))
    except ImportError:
        pass
    for directory in directories:
        for name in _LIBRARY_FILES:
            path = os.path.join(directory, name)
            if os.path.exists(path):
                yield path
    found = ctypes.util.find_library("kinematic_joints")
    if found:
        yield found
    yield "libkinematic_joints.so.0"


def _load():
    errors = []
    for candidate in _candidates():
        try:
            lib = ctypes.CDLL(candidate)
        except OSError as error:
            errors.append(str(error))
            continue
        for name, (restype, argtypes) in _PROTOTYPES.items():
            function = getattr(lib, name)
            function.restype = restype
            function.argtypes = argtypes
        if lib.kj_check_abi(ABI_VERSION) != OK:
            raise ImportError(f"{candidate}: {lib.kj_last_error_message().decode()}")
        return lib
    raise ImportError("kinematic_joints: the native library (libkinematic_joints) is neither inside the package nor "
                      "installed: install the wheel the build makes (cmake --build BUILD --target python_wheel), or "
                      "cmake --install the library, or set KINEMATIC_JOINTS_LIBRARY to its path. Tried: " + "; ".join(errors))


lib = _load()


def check(status):
    """Raise KjError with the library's message for a failed status."""
    if status != OK:
        raise KjError(status, lib.kj_last_error_message().decode("utf-8", "replace"))
