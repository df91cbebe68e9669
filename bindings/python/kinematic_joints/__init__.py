"""kinematic-joints: an exact, purely kinematic solver for closed kinematic chains, over its C ABI.

Build a Mechanism (or read one with Mechanism.from_file), drive its joints, solve, and read the
poses. Lengths in mm, angles in degrees, quaternions (x, y, z, w). Bulk results are NumPy arrays.

The native library is found in this package (a wheel carries it), then where `cmake --install` put
it, then on the system loader's path; KINEMATIC_JOINTS_LIBRARY, when set, names it instead.
"""
from ._native import (COUPLING_GEAR, COUPLING_LINEAR, COUPLING_RACK_AND_PINION, JOINT_CYLINDRICAL, JOINT_DISTANCE, JOINT_PLANAR,
                      JOINT_POINT_IN_PLANE, JOINT_POINT_ON_LINE, JOINT_PRISMATIC, JOINT_REVOLUTE, JOINT_SCREW, JOINT_SPHERICAL,
                      JOINT_UNIVERSAL, WORLD, KjError, lib)
from .definitions import BodyDefinition, JointDefinition
from .joint_types import JointTypeInfo, joint_type_info
from .mechanism import JointState, Mechanism, solve_batch, solve_batch_poses
from .reports import (AssemblyReport, BodyPose, DebugDraw, JointReadout, SolveReport, ValidationMessage, ValidationReport, VelocityReport,
                      Singularity, COORDINATE_LIMITED, COORDINATE_DRIVEN, COORDINATE_CLAMPED, COORDINATE_HELD, DRAW_AXIS, DRAW_SYMBOL,
                      DRAW_LIMIT, DRAW_CONNECTOR, DRAW_GAP, DRAW_TARGET, DRAW_TARGET_LINE, DRAW_ANCHOR, DRAW_VALUE, STYLE_BODY_A,
                      STYLE_BODY_B, STYLE_NEAR_LIMIT, STYLE_OPEN, STYLE_UNREACHABLE, STYLE_DRIVEN)

__version__ = lib.kj_version_string().decode()

__all__ = ["Mechanism", "KjError", "SolveReport", "VelocityReport", "Singularity", "JointReadout", "DebugDraw", "DRAW_AXIS", "DRAW_SYMBOL", "DRAW_LIMIT", "DRAW_CONNECTOR", "DRAW_GAP", "DRAW_TARGET", "DRAW_TARGET_LINE", "DRAW_ANCHOR", "DRAW_VALUE", "STYLE_BODY_A", "STYLE_BODY_B", "STYLE_NEAR_LIMIT", "STYLE_OPEN", "STYLE_UNREACHABLE", "STYLE_DRIVEN", "COORDINATE_LIMITED", "COORDINATE_DRIVEN", "COORDINATE_CLAMPED", "COORDINATE_HELD", "AssemblyReport", "ValidationReport", "ValidationMessage", "BodyPose",
           "JointState", "BodyDefinition", "JointDefinition", "WORLD", "JOINT_REVOLUTE", "JOINT_PRISMATIC", "JOINT_SPHERICAL",
           "JOINT_UNIVERSAL", "JOINT_CYLINDRICAL", "JOINT_PLANAR", "JOINT_SCREW", "JOINT_POINT_ON_LINE", "JOINT_POINT_IN_PLANE",
           "JOINT_DISTANCE", "COUPLING_LINEAR", "COUPLING_GEAR", "COUPLING_RACK_AND_PINION", "solve_batch", "solve_batch_poses", "JointTypeInfo", "joint_type_info", "__version__"]
