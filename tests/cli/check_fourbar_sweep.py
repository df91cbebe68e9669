"""Checks a `kj sweep --csv` of examples/mechanisms/fourbar.json against Freudenstein's equation.

The rocker angle from +x (the joint rocker_ground reports absolute angles) must follow the closed form
on the branch it was assembled on, through the whole crank turn, to 1e-7 deg. With --velocities
(`rate:` columns, the crank at STEP deg per second), the rocker's rate must follow the loop equation
differentiated, w4 = a w2 sin(t2 - t3) / (c sin(t4 - t3)), to 1e-7 deg/s.
"""
import csv
import math
import sys

GROUND, CRANK, COUPLER, ROCKER = 200.0, 60.0, 180.0, 120.0


def rocker_angles(crank_deg):
    """Both solutions of Freudenstein's equation for the rocker angle (deg), for a crank angle (deg)."""
    t2 = math.radians(crank_deg)
    k1, k2 = GROUND / CRANK, GROUND / ROCKER
    k3 = (CRANK**2 - COUPLER**2 + ROCKER**2 + GROUND**2) / (2 * CRANK * ROCKER)
    a = math.cos(t2) - k1 - k2 * math.cos(t2) + k3
    b = -2 * math.sin(t2)
    c = k1 - (k2 + 1) * math.cos(t2) + k3
    root = math.sqrt(b * b - 4 * a * c)
    return [math.degrees(2 * math.atan2(-b + s * root, 2 * a)) for s in (1, -1)]


def angle_gap(x, y):
    return abs((x - y + 180.0) % 360.0 - 180.0)


def rocker_rate(crank_deg, rocker_deg, crank_rate):
    """The rocker's angular velocity (deg/s) from the loop a e^(i t2) + b e^(i t3) = d + c e^(i t4)."""
    t2, t4 = math.radians(crank_deg), math.radians(rocker_deg)
    bx = GROUND + ROCKER * math.cos(t4) - CRANK * math.cos(t2)
    by = ROCKER * math.sin(t4) - CRANK * math.sin(t2)
    t3 = math.atan2(by, bx)
    return CRANK * crank_rate * math.sin(t2 - t3) / (ROCKER * math.sin(t4 - t3))


def main(path):
    rows = list(csv.DictReader(open(path)))
    assert len(rows) >= 36, f"expected a full crank turn, got {len(rows)} rows"
    first = rows[0]
    branch = min(range(2), key=lambda s: angle_gap(float(first["rocker_ground"]), rocker_angles(float(first["ground_crank"]))[s]))
    worst = 0.0
    for row in rows:
        assert row["converged"] == "1", f"step {row['step']} did not converge"
        expected = rocker_angles(float(row["ground_crank"]))[branch]
        worst = max(worst, angle_gap(float(row["rocker_ground"]), expected))
    print(f"{len(rows)} steps, largest rocker error {worst:.3e} deg")
    assert worst < 1e-7, f"rocker off Freudenstein by {worst} deg"
    if "rate:rocker_ground" in first:
        crank_rate = float(rows[1]["ground_crank"]) - float(rows[0]["ground_crank"])  # one STEP per second
        worst_rate = 0.0
        for row in rows:
            assert row["velocities_met"] == "1", f"step {row['step']}: velocities not met"
            assert abs(float(row["rate:ground_crank"]) - crank_rate) < 1e-9
            expected = rocker_rate(float(row["ground_crank"]), float(row["rocker_ground"]), crank_rate)
            worst_rate = max(worst_rate, abs(float(row["rate:rocker_ground"]) - expected))
        print(f"largest rocker rate error {worst_rate:.3e} deg/s")
        assert worst_rate < 1e-7, f"rocker rate off the loop equation by {worst_rate} deg/s"


if __name__ == "__main__":
    main(sys.argv[1])
