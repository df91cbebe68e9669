"""Joint types as the library's joint table describes them (kj_joint_type_get_info): the package
asks here for a type's coordinates and units instead of keeping rules of its own."""
import ctypes
from dataclasses import dataclass
from functools import lru_cache
from typing import Tuple

from . import _native as n
from ._native import check, lib

_UNITS = {0: "deg", 1: "mm"}
_AXIS_USE = {0: "unused", 1: "optional", 2: "required"}


@dataclass(frozen=True)
class JointTypeInfo:
    """A joint type: its file name, its free coordinates with their units ("deg" or "mm"), which of
    them take drives and limits, and which one is its value."""

    type_code: int
    name: str
    structural_rows: int
    coordinate_names: Tuple[str, ...]
    coordinate_units: Tuple[str, ...]
    scalar_coordinate_count: int
    """leading coordinates that take drives and limits; 0: the type takes none"""
    value_coordinate: int
    value_unit: str
    value_wraps: bool
    axis_a: str
    """"required" or "unused\""""
    axis_b: str
    """"required", "optional" (zero: as assembled) or "unused\""""
    axes_perpendicular: bool


@lru_cache(maxsize=None)
def joint_type_info(type_code: int) -> JointTypeInfo:
    """The library's description of joint type `type_code` (a JOINT_* constant); KjError for an unknown one."""
    info = n.JointTypeInfo()
    info.struct_size = ctypes.sizeof(info)
    check(lib.kj_joint_type_get_info(type_code, ctypes.byref(info)))
    count = info.coordinate_count
    return JointTypeInfo(type_code, info.name.decode(), info.structural_rows,
                         tuple(info.coordinate_names[c].decode() for c in range(count)),
                         tuple(_UNITS[info.coordinate_units[c]] for c in range(count)), info.scalar_coordinate_count,
                         info.value_coordinate, _UNITS[info.value_unit], bool(info.value_wraps), _AXIS_USE[info.axis_a_use],
                         _AXIS_USE[info.axis_b_use], bool(info.axes_perpendicular))
