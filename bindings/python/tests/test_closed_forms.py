"""The binding drives the real library: closed forms on fourbar and delta19, inverse mode, batches."""
import math

import pytest

import kinematic_joints as kj
from kinematic_joints import reference


def freudenstein_deg(crank_deg, sign, a=60.0, b=180.0, c=120.0, d=200.0):
    t2 = math.radians(crank_deg)
    k1, k2, k3 = d / a, d / c, (a * a - b * b + c * c + d * d) / (2 * a * c)
    A = math.cos(t2) - k1 - k2 * math.cos(t2) + k3
    B = -2 * math.sin(t2)
    C = k1 - (k2 + 1) * math.cos(t2) + k3
    return math.degrees(2 * math.atan2(-B + sign * math.sqrt(B * B - 4 * A * C), 2 * A))


def wrap(deg):
    return math.remainder(deg, 360.0)


@pytest.mark.parametrize("open_branch", [True, False])
def test_fourbar_rocker_follows_freudenstein(open_branch):
    built = reference.fourbar(open_branch)
    m, j = built.mechanism, built.joints
    sign = min((1.0, -1.0), key=lambda s: abs(wrap(freudenstein_deg(60.0, s) - built.rocker_angle_deg)))
    worst = 0.0
    for crank in range(60, 421, 3):
        m.set_drive(j["ground_crank"], crank)
        assert m.solve().converged
        worst = max(worst, abs(wrap(m.joint_value(j["rocker_ground"]) - freudenstein_deg(crank, sign))))
    assert worst < 1e-6
    assert m.joint_value(j["ground_crank"]) == pytest.approx(420.0, abs=1e-9)  # continuous across the turn


def delta_forward(q_deg):
    """Closed-form forward kinematics: the lower intersection of three spheres."""
    p = reference.DELTA
    alpha = math.radians(p["arm_angle_deg"])
    centres = []
    for i in range(3):
        phi = 2 * math.pi * i / 3
        u = (math.cos(phi), math.sin(phi), 0.0)
        angle = alpha + math.radians(q_deg[i])
        r = p["base_radius"] + p["arm"] * math.cos(angle) - p["platform_radius"]
        centres.append((r * u[0], r * u[1], -p["arm"] * math.sin(angle)))
    s0, s1, s2 = centres
    sub = lambda a, b: [x - y for x, y in zip(a, b)]
    dot = lambda a, b: sum(x * y for x, y in zip(a, b))
    d = math.sqrt(dot(sub(s1, s0), sub(s1, s0)))
    ex = [c / d for c in sub(s1, s0)]
    i_ = dot(ex, sub(s2, s0))
    ey = sub(sub(s2, s0), [i_ * c for c in ex])
    ny = math.sqrt(dot(ey, ey))
    ey = [c / ny for c in ey]
    ez = [ex[1] * ey[2] - ex[2] * ey[1], ex[2] * ey[0] - ex[0] * ey[2], ex[0] * ey[1] - ex[1] * ey[0]]
    j_ = dot(ey, sub(s2, s0))
    x = d / 2
    y = (i_ * i_ + j_ * j_) / (2 * j_) - i_ / j_ * x
    z = math.sqrt(p["rod"] ** 2 - x * x - y * y)
    candidates = [[s0[k] + x * ex[k] + y * ey[k] + sign * z * ez[k] for k in range(3)] for sign in (1, -1)]
    return min(candidates, key=lambda c: c[2])


def test_delta19_forward_trajectory_matches_closed_form():
    built = reference.delta19()
    m, j, b = built.mechanism, built.joints, built.bodies
    report = m.validate()
    assert (report.joint_count, report.mobility, report.grubler_dof, report.undriven_dof) == (19, 4, 4, 0)
    for k in range(0, 200, 5):
        motors, tcp = reference.delta19_forward_step(k)
        m.set_drive_values([j["motor_0"], j["motor_1"], j["motor_2"], j["tcp_rot"]], motors + [tcp])
        assert m.solve().converged
        pose = m.body_pose(b["platform"])
        assert math.dist(pose.position, delta_forward(motors)) < 1e-6
        assert abs(pose.rotation[3]) == pytest.approx(1.0, abs=1e-12)  # orientation kept


def test_delta19_inverse_round_trip():
    built = reference.delta19()
    m, j, b = built.mechanism, built.joints, built.bodies
    motors, _ = reference.delta19_forward_step(30)
    m.set_drive_values([j["motor_0"], j["motor_1"], j["motor_2"]], motors)
    assert m.solve().converged
    target = m.body_pose(b["platform"]).position
    m.set_drive(j["motor_0"], 0.0)
    m.solve()
    before = m.body_poses()
    values, reachable = m.solve_inverse(b["platform"], (0, 0, 0), target)
    assert reachable
    assert values[:3] == pytest.approx(motors, abs=1e-6)
    assert (m.body_poses() == before).all()  # a pure query
    assert m.drive_to_position(b["platform"], (0, 0, 0), target)
    assert math.dist(m.body_pose(b["platform"]).position, target) < 1e-6
    assert not m.drive_to_position(b["platform"], (0, 0, 0), (0, 0, -3000))  # out of reach


def test_batch_matches_solving_each_alone():
    alone = [reference.delta19() for _ in range(6)]
    batched = [reference.delta19() for _ in range(6)]
    for k in range(0, 60, 3):
        for j, (a, b) in enumerate(zip(alone, batched)):
            motors, tcp = reference.delta19_forward_step(k, phase=j)
            for built in (a, b):
                built.mechanism.set_drive_values([built.joints[f"motor_{i}"] for i in range(3)] + [built.joints["tcp_rot"]], motors + [tcp])
        for a in alone:
            a.mechanism.solve()
        reports = kj.solve_batch([b.mechanism for b in batched], threads=2)
        assert all(r.converged for r in reports)
        for a, b in zip(alone, batched):
            assert (a.mechanism.body_poses() == b.mechanism.body_poses()).all()
    with pytest.raises(kj.KjError, match="twice"):
        kj.solve_batch([batched[0].mechanism, batched[0].mechanism])


@pytest.mark.parametrize("joint_type", [kj.JOINT_PRISMATIC, kj.JOINT_REVOLUTE])
def test_a_pinned_body_misses_its_whole_drive_in_the_drives_unit(joint_type):
    # A spherical joint pins the driven body to the world: nothing moves, the chain stays whole and
    # the report gives the miss in mm for a slide, in degrees for a turn.
    with kj.Mechanism() as m:
        body = m.add_body("pinned")
        driven = m.add_joint(joint_type, kj.WORLD, body, axis_a=(1, 0, 0))
        m.add_joint(kj.JOINT_SPHERICAL, kj.WORLD, body, anchor_a=(0, 30, 0), anchor_b=(0, 30, 0))
        m.set_drive(driven, 25.0)
        report = m.solve()
        missed = 25.0 - m.joint_value(driven)
        assert not report.converged and missed > 24.0
        by_unit = report.drive_position_mm if joint_type == kj.JOINT_PRISMATIC else report.drive_angle_deg
        other = report.drive_angle_deg if joint_type == kj.JOINT_PRISMATIC else report.drive_position_mm
        assert by_unit == pytest.approx(missed, abs=1e-9) and other == 0.0
        assert report.structural_position_mm < 1e-9 and report.structural_angle_deg < 1e-9
        assert m.last_report().drive_residual_mm == report.drive_residual_mm


def test_a_gear_train_and_a_screw_move_by_their_ratios_and_lead():
    m = kj.Mechanism()
    w1, w2, nut = m.add_body("w1"), m.add_body("w2", position=(30, 0, 0)), m.add_body("nut", position=(0, 80, 0))
    motor = m.add_joint(kj.JOINT_REVOLUTE, kj.WORLD, w1)
    idler = m.add_joint(kj.JOINT_REVOLUTE, kj.WORLD, w2, anchor_a=(30, 0, 0))
    thread = m.add_joint(kj.JOINT_SCREW, kj.WORLD, nut, anchor_a=(0, 80, 0), lead=-4.0)
    m.add_coupling(kj.COUPLING_GEAR, motor, idler, ratio=-0.5)
    m.add_coupling(kj.COUPLING_LINEAR, motor, thread, ratio=2.0, offset=10.0)
    assert m.coupling_count == 2
    assert m.joint_definition(thread).lead == -4.0
    for angle in (0.0, 100.0, 725.0):
        m.set_drive(motor, angle)
        assert m.solve().converged
        assert abs(m.joint_value(idler) + 0.5 * angle) < 1e-9
        turn = 2.0 * angle + 10.0
        assert abs(m.joint_value(thread) - turn) < 1e-9
        assert abs(m.body_poses()[nut][2] - (-4.0 * turn / 360.0)) < 1e-9  # a left-handed thread descends
    with pytest.raises(kj.KjError) as error:
        m.add_coupling(kj.COUPLING_GEAR, motor, motor)
    assert "two different joints" in str(error.value)


def test_a_cylindrical_joints_turn_and_slide_are_driven_each_on_its_own():
    # A sleeve on a shaft along z: its point (30, 0, 0) at (30 cos a, 30 sin a, slide).
    m = kj.Mechanism()
    sleeve = m.add_body("sleeve")
    shaft = m.add_joint(kj.JOINT_CYLINDRICAL, kj.WORLD, sleeve)
    assert m.scalar_coordinate_count(shaft) == 2
    m.set_coordinate_drive(shaft, 0, 40.0)
    m.set_coordinate_drive(shaft, 1, 15.0)
    m.set_coordinate_limits(shaft, 1, (-20.0, 20.0))
    assert m.solve().converged
    pose = m.body_pose(sleeve)
    position, rotation = pose.position, pose.rotation
    assert abs(position[2] - 15.0) < 1e-9
    assert abs(rotation[2] - math.sin(math.radians(20.0))) < 1e-9 and abs(rotation[3] - math.cos(math.radians(20.0))) < 1e-9
    turn = m.coordinate_state(shaft, 0)
    assert turn.is_angle == 1 and turn.driven == 1 and abs(turn.value - 40.0) < 1e-9
    slide = m.coordinate_state(shaft, 1)
    assert slide.is_angle == 0 and slide.use_limits == 1 and (slide.lower_limit, slide.upper_limit) == (-20.0, 20.0)
    assert m.active_joints() == [shaft, shaft] and m.active_coordinates() == [0, 1]
    with pytest.raises(kj.KjError) as error:
        m.set_drive(shaft, 1.0)
    assert "0 (angle) and 1 (slide)" in str(error.value)
    with pytest.raises(kj.KjError) as error:
        m.set_coordinate_drive(shaft, 2, 1.0)
    assert "coordinate = 2" in str(error.value)


@pytest.mark.parametrize("joint_type, count", [(kj.JOINT_REVOLUTE, 1), (kj.JOINT_UNIVERSAL, 2), (kj.JOINT_SPHERICAL, 3),
                                               (kj.JOINT_POINT_ON_LINE, 4), (kj.JOINT_POINT_IN_PLANE, 5), (kj.JOINT_DISTANCE, 5)])
def test_every_joint_reads_all_its_coordinates(joint_type, count):
    """A body slid 7 mm on a joint to the world (along the line, or in the plane whose normal is x):
    every free coordinate read, each type's own count."""
    with kj.Mechanism() as m:
        body = m.add_body("body")
        axis_b = (0, 1, 0) if joint_type == kj.JOINT_UNIVERSAL else (0, 0, 0)
        joint = m.add_joint(joint_type, kj.WORLD, body, axis_a=(1, 0, 0), axis_b=axis_b, anchor_b=(0, 0, 0),
                            distance=10.0 if joint_type == kj.JOINT_DISTANCE else 0.0)
        m.set_body_pose(body, (0, 7.0, 0) if joint_type == kj.JOINT_POINT_IN_PLANE else (7.0, 0, 0))
        coordinates = m.joint_coordinates(joint)
        assert len(coordinates) == count == len(kj.joint_type_info(joint_type).coordinate_names)
        if joint_type in (kj.JOINT_POINT_ON_LINE, kj.JOINT_POINT_IN_PLANE):
            assert min(abs(abs(coordinates[:2]) - 7.0)) < 1e-9, coordinates  # the in-plane axes are the plane's own


def test_a_slide_on_a_line_is_swept_in_millimetres():
    """The sweep's unit is the joint table's: a point-on-line joint's value is a length."""
    from kinematic_joints.sweep import sweep
    with kj.Mechanism() as m:
        bead = m.add_body("bead")
        m.add_joint(kj.JOINT_POINT_ON_LINE, kj.WORLD, bead, axis_a=(1, 0, 0), name="wire")
        result = sweep(m, "wire", [0.0, 5.0, 10.0])
        assert result.drive_unit == "mm"
        assert abs(m.body_pose(bead).position[0] - 10.0) < 1e-9
    assert kj.joint_type_info(kj.JOINT_POINT_ON_LINE).value_unit == "mm"
    assert kj.joint_type_info(kj.JOINT_PLANAR).coordinate_units == ("mm", "mm", "deg")
    with pytest.raises(kj.KjError, match="not a known joint type"):
        kj.joint_type_info(42)


def test_slider_crank_velocities_follow_the_closed_form():
    """The slider's velocity, x' = -r w sin t (1 + r cos t / sqrt(l^2 - r^2 sin^2 t)), as the slider body's
    velocity, as its joint's rate and in a (body_count, 6) array, through both dead centres."""
    built = reference.slidercrank()
    m, j, b = built.mechanism, built.joints, built.bodies
    r, l, w = 50.0, 150.0, 90.0
    for crank in range(90, 451, 15):
        m.set_drive(j["ground_crank"], crank)
        assert m.solve().converged
        report = m.solve_velocities([w])
        assert report.met
        t = math.radians(crank)
        expected = -r * math.radians(w) * math.sin(t) * (1 + r * math.cos(t) / math.sqrt(l * l - (r * math.sin(t)) ** 2))
        twists = m.body_velocities()
        assert twists.shape == (m.body_count, 6)
        assert twists[b["slider"], 0] == pytest.approx(expected, abs=1e-8)
        assert m.joint_rate(j["slider_track"]) == pytest.approx(expected, abs=1e-8)
        assert twists[b["crank"], 5] == pytest.approx(w, abs=1e-9)
        assert math.hypot(*m.point_velocity(b["crank"], [r, 0, 0])[:2]) == pytest.approx(r * math.radians(w), abs=1e-9)
    with pytest.raises(kj.KjError):
        m.solve_velocities([1.0, 2.0])  # one active coordinate


def test_slider_crank_accelerations_follow_the_closed_form():
    """The slider at x = r cos t + S, S = sqrt(l^2 - r^2 sin^2 t): x'' = x_tt w^2 + x_t a, as the slider
    body's acceleration, as its joint's and in a (body_count, 6) array; the crank pin's acceleration
    has its tangential part r a and its centripetal part r w^2."""
    built = reference.slidercrank()
    m, j, b = built.mechanism, built.joints, built.bodies
    r, l, w, a = 50.0, 150.0, 90.0, -40.0
    for crank in range(90, 451, 15):
        m.set_drive(j["ground_crank"], crank)
        assert m.solve().converged
        m.solve_velocities([w])
        assert m.solve_accelerations([a]).met
        t = math.radians(crank)
        s, c = math.sin(t), math.cos(t)
        root = math.sqrt(l * l - (r * s) ** 2)
        x_t = -r * s - r * r * s * c / root
        x_tt = -r * c - r * r * (c * c - s * s) / root - r ** 4 * s * s * c * c / root ** 3
        expected = x_tt * math.radians(w) ** 2 + x_t * math.radians(a)
        accelerations = m.body_accelerations()
        assert accelerations.shape == (m.body_count, 6)
        assert accelerations[b["slider"], 0] == pytest.approx(expected, abs=1e-8)
        assert m.joint_acceleration(j["slider_track"]) == pytest.approx(expected, abs=1e-8)
        assert accelerations[b["crank"], 5] == pytest.approx(a, abs=1e-9)
        pin = m.point_acceleration(b["crank"], [r, 0, 0])
        assert math.hypot(*pin[:2]) == pytest.approx(r * math.hypot(math.radians(a), math.radians(w) ** 2), abs=1e-8)
    m.set_drive(j["ground_crank"], 10.0)
    with pytest.raises(kj.KjError, match="velocities"):
        m.solve_accelerations([a])  # the velocities are of the pose before


def test_the_slider_cranks_singularity_at_its_dead_centre_when_driven_at_the_slider():
    """Driven at the slider, the crank is undetermined at the dead centre: the measure falls with the
    slider's slope x_t = -r s (1 + r c / S) and names the crank's joints, not the slider's own."""
    built = reference.slidercrank()
    m, j, b = built.mechanism, built.joints, built.bodies
    r, l = 50.0, 150.0
    measures = []
    for crank in (8.0, 4.0, 2.0):
        m.clear_drive(j["slider_track"])
        m.set_drive(j["ground_crank"], crank)
        assert m.solve().converged
        m.clear_drive(j["ground_crank"])
        m.set_drive(j["slider_track"], m.joint_value(j["slider_track"]))
        report = m.solve()
        s = m.singularity(b["slider"])
        assert report.constraint_singularity >= s.constraint_measure * (1 - 1e-9)
        t = math.radians(crank)
        slope = abs(-r * math.sin(t) * (1 + r * math.cos(t) / math.sqrt(l * l - (r * math.sin(t)) ** 2)))
        measures.append(s.constraint_measure / slope)
        assert set(s.constraint_joints) == {j["ground_crank"], j["crank_rod"], j["rod_slider"]}
    assert measures[2] == pytest.approx(measures[1], rel=5e-3)


def test_the_drive_jacobian_maps_rates_to_velocities_and_back():
    """The slider-crank's crank pin: its Jacobian column times the rate is its velocity, and the rate
    asked for that velocity is the rate back."""
    built = reference.slidercrank()
    m, j, b = built.mechanism, built.joints, built.bodies
    m.set_drive(j["ground_crank"], 120.0)
    assert m.solve().converged
    m.solve_velocities([40.0])
    column = m.drive_jacobian(b["crank"], [0.0, 50.0, 0.0])
    assert column.shape == (3, 1)
    velocity = m.point_velocity(b["crank"], [0.0, 50.0, 0.0])
    assert 40.0 * column[:, 0] == pytest.approx(velocity, abs=1e-9)
    assert m.drive_jacobian(b["slider"]).shape == (6, 1)
    rates, reachable = m.drive_rates_for_point_velocity(b["crank"], [0.0, 50.0, 0.0], velocity)
    assert reachable and rates[0] == pytest.approx(40.0, abs=1e-9)
