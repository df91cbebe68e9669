"""solve_batch_poses: drives for many mechanisms in one array, poses back as one array."""
import numpy
import pytest

import kinematic_joints as kj
from kinematic_joints import reference


def delta19_drives(k, phase):
    motors, tcp = reference.delta19_forward_step(k, phase=phase)
    return motors + [tcp]


def test_batched_poses_are_the_poses_of_solving_each_alone():
    count = 7
    alone = [reference.delta19() for _ in range(count)]
    batched = [reference.delta19() for _ in range(count)]
    for built in alone + batched:  # the drives' order is the active joints' order
        assert built.mechanism.active_joints() == [built.joints[f"motor_{i}"] for i in range(3)] + [built.joints["tcp_rot"]]
    for k in range(0, 40, 4):
        drives = numpy.array([delta19_drives(k, phase=j) for j in range(count)])
        for a, row in zip(alone, drives):
            a.mechanism.set_drive_values(a.mechanism.active_joints(), row)
            assert a.mechanism.solve().converged
        poses, converged = kj.solve_batch_poses([b.mechanism for b in batched], drives, threads=1 + k % 2)
        assert poses.shape == (count, alone[0].mechanism.body_count, 7) and poses.dtype == numpy.float64
        assert converged.dtype == bool and converged.all()
        for index, a in enumerate(alone):
            assert numpy.array_equal(poses[index], a.mechanism.body_poses())
            assert numpy.array_equal(batched[index].mechanism.body_poses(), a.mechanism.body_poses())


def test_coordinates_of_a_cylindrical_joint_are_driven_from_their_columns():
    def sleeve_on_shaft():
        m = kj.Mechanism()
        sleeve = m.add_body("sleeve")
        shaft = m.add_joint(kj.JOINT_CYLINDRICAL, kj.WORLD, sleeve)
        m.set_coordinate_drive(shaft, 0, 0.0)
        m.set_coordinate_drive(shaft, 1, 0.0)
        return m, sleeve, shaft

    mechanisms = [sleeve_on_shaft() for _ in range(3)]
    drives = numpy.array([[10.0, 5.0], [-30.0, 12.5], [90.0, -7.0]])  # deg, mm
    poses, converged = kj.solve_batch_poses([m for m, _, _ in mechanisms], drives)
    assert converged.all()
    for (m, sleeve, shaft), row, pose in zip(mechanisms, drives, poses):
        assert m.coordinate_state(shaft, 0).value == pytest.approx(row[0], abs=1e-9)
        assert pose[sleeve][2] == pytest.approx(row[1], abs=1e-9)
        assert pose[sleeve][5] == pytest.approx(numpy.sin(numpy.radians(row[0] / 2)), abs=1e-12)  # qz of a turn about z


@pytest.mark.parametrize("drives, message", [
    (numpy.zeros((3, 4)), "must be a \\(2, active coordinates\\) array"),
    (numpy.zeros(8), "must be a \\(2, active coordinates\\) array"),
    (numpy.zeros((2, 3)), "mechanism 0 has 4 active coordinates, the drives' rows 3"),
    (numpy.array([[0.0, 0.0, 0.0, 0.0], [0.0, float("nan"), 0.0, 0.0]]), "finite"),
    (numpy.array([[0.0, 0.0, 0.0, 0.0], [0.0, 2e9, 0.0, 0.0]]), "finite"),
])
def test_bad_drives_are_refused_before_any_mechanism_changes(drives, message):
    built = [reference.delta19() for _ in range(2)]
    mechanisms = [b.mechanism for b in built]
    for m in mechanisms:
        m.solve()
    before = [m.save_state() for m in mechanisms]
    with pytest.raises(ValueError, match=message):
        kj.solve_batch_poses(mechanisms, drives)
    assert [m.save_state() for m in mechanisms] == before


def test_mechanisms_of_different_sizes_are_refused_whole():
    delta = reference.delta19().mechanism
    other = reference.delta19().mechanism
    fourbar = kj.Mechanism()
    crank = fourbar.add_body("crank")
    fourbar.set_drive(fourbar.add_joint(kj.JOINT_REVOLUTE, kj.WORLD, crank), 0.0)
    for count in (1, 2, 3):  # four active coordinates each, so that only the body counts differ
        extra = fourbar.add_body(f"extra_{count}")
        fourbar.set_drive(fourbar.add_joint(kj.JOINT_REVOLUTE, kj.WORLD, extra), 0.0)
    before = delta.save_state()
    with pytest.raises(ValueError, match="mechanism 2 has 4 bodies, mechanism 0 14"):
        kj.solve_batch_poses([delta, other, fourbar], numpy.zeros((3, 4)))
    assert delta.save_state() == before


def test_a_drive_cleared_or_added_between_batches_changes_the_columns_taken():
    built = reference.delta19()
    m = built.mechanism
    drives = numpy.array([delta19_drives(4, phase=0)])
    kj.solve_batch_poses([m], drives)
    tool = built.joints["tcp_rot"]
    m.clear_drive(tool)
    with pytest.raises(ValueError, match="has 3 active coordinates, the drives' rows 4"):
        kj.solve_batch_poses([m], drives)
    poses, converged = kj.solve_batch_poses([m], drives[:, :3])
    assert converged.all()
    m.set_drive(tool, 0.0)
    twin = reference.delta19().mechanism
    twin.set_drive_values(twin.active_joints(), drives[0])
    twin.solve()
    snapshot = twin.save_state()
    kj.solve_batch_poses([m], drives)
    assert m.joint_value(tool) == pytest.approx(drives[0][3], abs=1e-9)
    m.restore_state(snapshot)  # the twin's drives: all four active again
    poses, _ = kj.solve_batch_poses([m], drives)
    assert numpy.array_equal(poses[0], twin.body_poses())
