"""The file calls from Python: a JSON round trip that solves bit-identically, MJCF import with its
notes, and errors that carry the position."""
import math
import os

import pytest

import kinematic_joints as kj
from kinematic_joints.mechanism import Mechanism

HERE = os.path.dirname(__file__)
EXAMPLES = os.path.join(HERE, "..", "..", "..", "examples", "mechanisms")
MODELS = os.path.join(HERE, "..", "..", "..", "tests", "models")


def test_json_round_trip_solves_bit_identically():
    original = Mechanism.from_file(os.path.join(EXAMPLES, "fourbar.json"))
    copy = Mechanism.from_json(original.to_json())
    assert copy.to_json() == original.to_json()
    crank = original.find_joint("ground_crank")
    assert copy.joint_name(crank) == "ground_crank"
    for angle in range(60, 200, 7):
        for m in (original, copy):
            m.set_drive(crank, angle)
            assert m.solve().converged
        a, b = original.body_poses(), copy.body_poses()
        assert [list(map(float, row)) for row in a] == [list(map(float, row)) for row in b]  # bit for bit


def test_mjcf_import_carries_the_drivers_coupling():
    hand = Mechanism.from_file(os.path.join(MODELS, "mujoco_menagerie", "ufactory_xarm7_hand", "hand.xml"))
    assert hand.coupling_count == 1
    assert hand.validate().mobility == 1
    right, left = hand.find_joint("right_driver_joint"), hand.find_joint("left_driver_joint")
    hand.set_drive(right, 30.0)
    assert hand.solve().converged
    assert abs(hand.joint_value(left) - 30.0) < 1e-9
    assert hand.body_name(hand.find_body("left_finger")) == "left_finger"


def test_bad_files_raise_with_the_position():
    with pytest.raises(kj.KjError) as error:
        Mechanism.from_json('{"joints": [{"type": "hinge"}]}')
    assert "/joints/0/type" in str(error.value)
    with pytest.raises(kj.KjError) as error:
        Mechanism.from_mjcf("<mujoco>\n<worldbody><body>\n</mujoco>")
    assert "line" in str(error.value)


def test_urdf_four_bar_assembles_from_its_straight_start():
    """FourBar.urdf is straight and 10 m open at zero: a solve cannot close it, assembly can, onto one
    of the README's two mirror branches (joint_1 = +-2.425514528 rad at joint_0 = 0)."""
    four_bar = Mechanism.from_file(os.path.join(MODELS, "drake", "legacy_loop_joint", "FourBar.urdf"))
    four_bar.set_drive(four_bar.find_joint("joint_0"), 0.0)
    assert not four_bar.solve().converged
    report = four_bar.assemble()
    assert report.closed and report.open_group_count == 0
    joint_1 = math.radians(four_bar.joint_value(four_bar.find_joint("joint_1")))
    assert abs(abs(math.remainder(joint_1, 2 * math.pi)) - 2.425514528) < 1e-8


def test_assembly_within_a_budget():
    """The defaults spelt out give assemble()'s pose bit for bit; one start of one iteration cannot
    close the open FourBar.urdf and leaves it as it was; a budget out of range raises and changes nothing."""
    path = os.path.join(MODELS, "drake", "legacy_loop_joint", "FourBar.urdf")
    plain, spelt_out, starved = (Mechanism.from_file(path) for _ in range(3))
    for m in (plain, spelt_out, starved):
        m.set_drive(m.find_joint("joint_0"), 0.0)
    assert plain.assemble().closed
    assert spelt_out.assemble(max_starts=256, max_iterations=200, work_budget=5e9).closed
    assert (plain.body_poses() == spelt_out.body_poses()).all()
    before = starved.body_poses()
    report = starved.assemble(max_starts=1, max_iterations=1)
    assert not report.closed and report.starts == 1 and report.iterations <= 1
    assert (starved.body_poses() == before).all()
    for bad in ({"max_starts": 0}, {"max_iterations": 1001}, {"work_budget": float("nan")}, {"work_budget": 1e11}):
        with pytest.raises(kj.KjError, match="settings"):
            starved.assemble(**bad)
        assert (starved.body_poses() == before).all()
