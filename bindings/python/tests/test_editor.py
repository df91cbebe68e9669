"""The editor's calls: state snapshots (a restored mechanism continues bit for bit as a twin that
never left; a foreign or damaged one raises KjError and changes nothing) and joint readouts."""
import math

import pytest

import kinematic_joints as kj
from kinematic_joints import reference


def step(built, k):
    motors, tcp = reference.delta19_forward_step(k)
    j = built.joints
    built.mechanism.set_drive_values([j["motor_0"], j["motor_1"], j["motor_2"], j["tcp_rot"]], motors + [tcp])
    return built.mechanism.solve()


def test_a_restored_delta19_continues_as_its_twin():
    built, twin = reference.delta19(), reference.delta19()
    for k in range(20):
        step(built, k)
        step(twin, k)
    snapshot = built.mechanism.save_state()
    assert isinstance(snapshot, bytes)
    for k in range(200, 260):  # elsewhere, with another drive history
        step(built, 3 * k)
    built.mechanism.restore_state(snapshot)
    for k in range(20, 120):
        a, b = step(built, k), step(twin, k)
        assert (a.iterations, a.converged) == (b.iterations, b.converged)
        assert built.mechanism.body_poses().tobytes() == twin.mechanism.body_poses().tobytes()


def test_foreign_and_damaged_snapshots_raise_and_change_nothing():
    built = reference.delta19()
    step(built, 5)
    before = built.mechanism.body_poses().tobytes()
    with kj.Mechanism() as other:
        other.add_body("lonely")
        with pytest.raises(kj.KjError, match="another mechanism"):
            built.mechanism.restore_state(other.save_state())
    snapshot = bytearray(built.mechanism.save_state())
    snapshot[-1] ^= 0x01
    with pytest.raises(kj.KjError, match="damaged"):
        built.mechanism.restore_state(bytes(snapshot))
    with pytest.raises(kj.KjError, match="bytes long"):
        built.mechanism.restore_state(bytes(snapshot[:-8]))
    assert built.mechanism.body_poses().tobytes() == before


def test_joint_readouts_give_world_anchors_that_meet_at_a_closed_pose():
    built = reference.delta19()
    step(built, 7)
    readouts = built.mechanism.joint_readouts()
    assert len(readouts) == built.mechanism.joint_count
    for r in readouts:
        assert math.dist(r.anchor_a, r.anchor_b) < 1e-9 or r.type in (kj.JOINT_PRISMATIC,)
        assert r.residual_mm < 1e-9
    motor = readouts[built.joints["motor_0"]]
    assert motor.flags[0] & kj.COORDINATE_DRIVEN
    if motor.flags[0] & kj.COORDINATE_LIMITED:
        assert motor.to_lower == [motor.values[0] - motor.lower[0]]
    else:
        assert motor.to_lower == [math.inf]


def test_debug_draw_puts_the_anchors_where_the_readouts_say_and_marks_open_joints():
    built = reference.delta19()
    step(built, 3)
    m = built.mechanism
    readouts = m.joint_readouts()
    drawing = m.debug_draw()
    assert len(drawing.points) == 2 * len(readouts)
    for at, style, joint in zip(drawing.points, drawing.point_style, drawing.point_joint):
        anchor = readouts[joint].anchor_a if style & kj.STYLE_BODY_A else readouts[joint].anchor_b
        assert tuple(at) == anchor
    assert not (drawing.segment_kind == kj.DRAW_GAP).any()
    assert any(label.text.endswith("deg") for label in drawing.labels)
    platform = built.bodies["platform"]
    pose = m.body_pose(platform)
    m.set_body_pose(platform, (pose.position[0], pose.position[1], pose.position[2] + 3.0), pose.rotation)
    moved = m.debug_draw(connectors=False, labels=False)
    gaps = moved.segment_joint[moved.segment_kind == kj.DRAW_GAP]
    assert len(gaps) >= 4 and all(r.open for r in (m.joint_readouts()[j] for j in gaps))
    assert not moved.labels and not (moved.segment_kind == kj.DRAW_CONNECTOR).any()
