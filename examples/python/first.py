"""The README's first mechanism in Python: a crank on a motor, turned to 30 degrees."""
import kinematic_joints as kj

with kj.Mechanism() as m:
    crank = m.add_body("crank")
    motor = m.add_joint(kj.JOINT_REVOLUTE, kj.WORLD, crank, axis_a=(0, 0, 1))
    m.set_drive(motor, 30.0)  # degrees
    report = m.solve()
    x, y, z, w = m.body_pose(crank).rotation
    print(f"{report.termination}: the crank is at {m.joint_value(motor):.1f} deg, rotation ({x:.4f}, {y:.4f}, {z:.4f}, {w:.4f})")
