"""A mechanism's bodies and joints as they were defined, read back (kj_mechanism_get_body_def/_joint_def)."""
from dataclasses import dataclass
from typing import Optional, Tuple

Vector3 = Tuple[float, float, float]


@dataclass
class BodyDefinition:
    """A body as defined: its name, the pose it was added (assembled) in, and whether it is fixed."""

    name: str
    position: Vector3
    """mm"""
    rotation: Tuple[float, float, float, float]
    """quaternion (x, y, z, w)"""
    fixed: bool


@dataclass
class JointDefinition:
    """A joint as defined, in the caller's units: anchors and axes in each body's local frame (mm),
    limits in the unit of the type's value (joint_type_info(type_code).value_unit). `body_a` is -1 (WORLD) for a joint to the world."""

    name: str
    type: str
    """"revolute", "prismatic", "spherical", "universal", "cylindrical", "planar", "screw", "point_on_line",
    "point_in_plane" or "distance"."""
    type_code: int
    """The JOINT_* constant."""
    body_a: int
    body_b: int
    anchor_a: Vector3
    anchor_b: Vector3
    axis_a: Vector3
    axis_b: Vector3
    limits: Optional[Tuple[float, float]]
    value_at_assembly: float
    lead: float = 0.0
    """A screw's mm of slide per turn."""
    distance: float = 0.0
    """A distance joint's rod length (mm) as given; 0 took it from the assembled pose."""
