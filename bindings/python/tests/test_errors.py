"""Failed calls raise KjError with the library's own message and change nothing."""
import math

import pytest

import kinematic_joints as kj
from kinematic_joints import _native


def test_bad_input_raises_with_the_library_message():
    with kj.Mechanism() as m:
        crank = m.add_body("crank")
        with pytest.raises(kj.KjError, match="two different bodies") as error:
            m.add_joint(kj.JOINT_REVOLUTE, crank, crank)
        assert error.value.status == 1
        with pytest.raises(kj.KjError, match="zero vector"):
            m.add_joint(kj.JOINT_REVOLUTE, kj.WORLD, crank, axis_a=(0, 0, 0))
        with pytest.raises(kj.KjError, match="non-finite"):
            m.add_body("nan", position=(math.nan, 0, 0))
        with pytest.raises(kj.KjError, match="not a body"):
            m.add_joint(kj.JOINT_REVOLUTE, kj.WORLD, 42)
        with pytest.raises(kj.KjError, match="already exists"):
            m.add_body("crank")
        with pytest.raises(kj.KjError, match="no body is named"):
            m.find_body("nothing")
        assert (m.body_count, m.joint_count) == (1, 0)
        with pytest.raises(AttributeError):
            m.configure(no_such_setting=1)
        with pytest.raises(kj.KjError, match="tolerance_mm"):
            m.configure(tolerance_mm=-1.0)


def test_destroyed_mechanism_is_refused():
    m = kj.Mechanism()
    handle = m.id
    m.close()
    status = _native.lib.kj_mechanism_destroy(handle)
    assert status == 3  # KJ_ERROR_INVALID_HANDLE
    with pytest.raises(kj.KjError, match="stale"):
        _native.check(status)


def test_struct_layouts_match_the_c_compiler():
    """Every struct's size and every field's offset as the C compiler lays them out (tests/c/print_layout.c)."""
    import ctypes
    import os

    layout_file = os.environ.get("KJ_LAYOUT_FILE")
    if not layout_file:
        pytest.skip("KJ_LAYOUT_FILE (print_layout's output) not given")
    checked = 0
    for line in open(layout_file):
        key, kind, value = line.split()
        struct_name, _, field_name = key.partition(".")
        struct = _native.STRUCTS[struct_name]
        actual = ctypes.sizeof(struct) if kind == "size" else getattr(struct, field_name).offset
        assert actual == int(value), f"{key}: ctypes says {actual}, C says {value}"
        checked += 1
    assert checked >= 80


def test_a_configuration_error_is_in_the_validation_report_not_raised():
    with kj.Mechanism() as m:
        base = m.add_body("base", fixed=True)
        other = m.add_body("other_base", position=(500, 0, 0), fixed=True)
        link = m.add_body("link", position=(250, 0, 0))
        m.add_joint(kj.JOINT_REVOLUTE, base, link, anchor_b=(-250, 0, 0))
        m.add_joint(kj.JOINT_SPHERICAL, other, link, anchor_b=(250, 0, 0))
        report = m.validate()
        assert report.error_count == 1
        assert any("static bases" in message.text and message.severity == "error" for message in report.messages)
