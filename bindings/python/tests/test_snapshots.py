"""State snapshots: a restored mechanism continues bit for bit as a twin that never left; a
foreign or damaged snapshot raises KjError and changes nothing."""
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
