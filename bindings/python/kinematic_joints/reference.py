"""The reference mechanisms of docs/reference-mechanisms.md, built through this binding."""
import math
from dataclasses import dataclass, field
from typing import Dict, List

from ._native import JOINT_PRISMATIC, JOINT_REVOLUTE, JOINT_SPHERICAL, JOINT_UNIVERSAL, WORLD
from .mechanism import Mechanism


def _sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def _add(*vs):
    return tuple(sum(c) for c in zip(*vs))


def _scale(a, s):
    return tuple(x * s for x in a)


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _unit(a):
    n = math.sqrt(sum(x * x for x in a))
    return tuple(x / n for x in a)


@dataclass
class Built:
    """A reference mechanism: the Mechanism, its bodies and joints by name, its main drive and a traced point."""
    mechanism: Mechanism
    bodies: Dict[str, int] = field(default_factory=dict)
    joints: Dict[str, int] = field(default_factory=dict)
    drive: str = ""
    drive_range: tuple = (0.0, 360.0)
    outlines: List[List[tuple]] = field(default_factory=list)  # (body, local point) chains to draw
    traced: tuple = ("", (0.0, 0.0, 0.0))  # body name and local point whose path is plotted


def _joint_at(built, name, type, a, b, world, axis=(0, 0, 1), value=0.0, origins=None):
    origin_a = origins[a] if a != "world" else (0, 0, 0)
    origin_b = origins[b]
    body_a = WORLD if a == "world" else built.bodies[a]
    built.joints[name] = built.mechanism.add_joint(type, body_a, built.bodies[b], _sub(world, origin_a), _sub(world, origin_b),
                                                   axis, name=name, value_at_assembly=value)


def fourbar(open_branch: bool = True) -> Built:
    """Crank 60, coupler 180, rocker 120, ground 200; the crank and rocker joints read absolute angles."""
    a, b, c, d = 60.0, 180.0, 120.0, 200.0
    A = (a * math.cos(math.radians(60)), a * math.sin(math.radians(60)), 0.0)
    O4 = (d, 0.0, 0.0)
    ex = _sub(O4, A)
    dist = math.hypot(ex[0], ex[1])
    along = (b * b - c * c + dist * dist) / (2 * dist)
    across = math.sqrt(b * b - along * along) * (1 if open_branch else -1)
    ux, uy = ex[0] / dist, ex[1] / dist
    B = (A[0] + ux * along - uy * across, A[1] + uy * along + ux * across, 0.0)
    built = Built(Mechanism(), drive="ground_crank", drive_range=(60.0, 420.0))
    origins = {"frame": (0, 0, 0), "crank": (0, 0, 0), "coupler": A, "rocker": O4}
    for name, origin in origins.items():
        built.bodies[name] = built.mechanism.add_body(name, origin, fixed=(name == "frame"))
    rocker_deg = math.degrees(math.atan2(B[1], B[0] - d))
    _joint_at(built, "ground_crank", JOINT_REVOLUTE, "frame", "crank", (0, 0, 0), value=60.0, origins=origins)
    _joint_at(built, "crank_coupler", JOINT_REVOLUTE, "crank", "coupler", A, origins=origins)
    _joint_at(built, "coupler_rocker", JOINT_REVOLUTE, "coupler", "rocker", B, origins=origins)
    _joint_at(built, "rocker_ground", JOINT_REVOLUTE, "frame", "rocker", O4, value=rocker_deg, origins=origins)
    built.mechanism.set_drive(built.joints["ground_crank"], 60.0)
    # The coupler point that traces the classic curve: the apex of a triangle on the coupler.
    coupler_point = _sub(_add(A, _scale(_sub(B, A), 0.5), (-40.0 * (B[1] - A[1]) / b, 40.0 * (B[0] - A[0]) / b, 0)), A)
    built.outlines = [[("frame", (0, 0, 0)), ("crank", A), ("coupler", _sub(B, A)), ("rocker", (0, 0, 0))],
                      [("coupler", (0, 0, 0)), ("coupler", coupler_point), ("coupler", _sub(B, A))]]
    built.traced = ("coupler", coupler_point)
    built.rocker_angle_deg = rocker_deg
    return built


DELTA = dict(base_radius=200.0, arm=350.0, arm_angle_deg=30.0, rod=800.0, half_spacing=40.0, platform_radius=60.0)


def delta19() -> Built:
    p = DELTA
    alpha = math.radians(p["arm_angle_deg"])
    radial = p["base_radius"] + p["arm"] * math.cos(alpha) - p["platform_radius"]
    zp = -p["arm"] * math.sin(alpha) - math.sqrt(p["rod"] ** 2 - radial ** 2)
    C = (0.0, 0.0, zp)
    m = Mechanism()
    built = Built(m, drive="motor_0", drive_range=(-20.0, 40.0))
    built.platform_z = zp
    add = lambda name, origin, fixed=False: built.bodies.__setitem__(name, m.add_body(name, origin, fixed=fixed))
    add("base", (0, 0, 0), True)
    for name in ("platform", "tele_inner", "tcp"):
        add(name, C)
    add("tele_outer", (0, 0, 0))
    for i in range(3):
        phi = 2 * math.pi * i / 3
        u, t = (math.cos(phi), math.sin(phi), 0.0), (-math.sin(phi), math.cos(phi), 0.0)
        M = _scale(u, p["base_radius"])
        E = _add(M, _scale(u, p["arm"] * math.cos(alpha)), (0, 0, -p["arm"] * math.sin(alpha)))
        P = _add(C, _scale(u, p["platform_radius"]))
        add(f"arm_{i}", M)
        built.joints[f"motor_{i}"] = m.add_joint(JOINT_REVOLUTE, built.bodies["base"], built.bodies[f"arm_{i}"], M, (0, 0, 0), t,
                                                 name=f"motor_{i}", limits=(-45.0, 75.0))
        for side, tag in ((1.0, "a"), (-1.0, "b")):
            top, bottom = _add(E, _scale(t, side * p["half_spacing"])), _add(P, _scale(t, side * p["half_spacing"]))
            rod = f"rod_{i}_{tag}"
            add(rod, top)
            built.joints[f"upper_{i}_{tag}"] = m.add_joint(JOINT_UNIVERSAL, built.bodies[f"arm_{i}"], built.bodies[rod], _sub(top, M),
                                                           (0, 0, 0), t, _unit(_cross(t, _sub(P, E))), name=f"upper_{i}_{tag}")
            built.joints[f"lower_{i}_{tag}"] = m.add_joint(JOINT_SPHERICAL, built.bodies[rod], built.bodies["platform"],
                                                           _sub(bottom, top), _sub(bottom, C), name=f"lower_{i}_{tag}")
        built.outlines.append([("base", (0, 0, 0)), ("base", M), (f"arm_{i}", _sub(E, M)), ("platform", _sub(P, C)), ("platform", (0, 0, 0))])
    built.joints["tele_top"] = m.add_joint(JOINT_UNIVERSAL, built.bodies["base"], built.bodies["tele_outer"], axis_a=(1, 0, 0),
                                           axis_b=(0, 1, 0), name="tele_top")
    built.joints["tele_slide"] = m.add_joint(JOINT_PRISMATIC, built.bodies["tele_outer"], built.bodies["tele_inner"], axis_a=(0, 0, -1),
                                             name="tele_slide", limits=(-400.0, 400.0))
    built.joints["tele_bottom"] = m.add_joint(JOINT_SPHERICAL, built.bodies["tele_inner"], built.bodies["platform"], name="tele_bottom")
    built.joints["tcp_rot"] = m.add_joint(JOINT_REVOLUTE, built.bodies["platform"], built.bodies["tcp"], name="tcp_rot")
    for name in ("motor_0", "motor_1", "motor_2", "tcp_rot"):
        m.set_drive(built.joints[name], 0.0)
    built.traced = ("platform", (0.0, 0.0, 0.0))
    return built


def delta19_forward_step(k: int, phase: float = 0.0):
    """motor_i = 20 sin(2 pi k/200 + 2 pi i/3), tcp_rot = 90 sin(2 pi k/400)."""
    motors = [20.0 * math.sin(2 * math.pi * k / 200 + 2 * math.pi * i / 3 + phase) for i in range(3)]
    return motors, 90.0 * math.sin(2 * math.pi * k / 400 + phase)


def slidercrank() -> Built:
    r, l = 50.0, 150.0
    tip, pin = (0.0, r, 0.0), (math.sqrt(l * l - r * r), 0.0, 0.0)
    built = Built(Mechanism(), drive="ground_crank", drive_range=(90.0, 450.0))
    origins = {"frame": (0, 0, 0), "crank": (0, 0, 0), "rod": tip, "slider": pin}
    for name, origin in origins.items():
        built.bodies[name] = built.mechanism.add_body(name, origin, fixed=(name == "frame"))
    _joint_at(built, "ground_crank", JOINT_REVOLUTE, "frame", "crank", (0, 0, 0), value=90.0, origins=origins)
    _joint_at(built, "crank_rod", JOINT_REVOLUTE, "crank", "rod", tip, origins=origins)
    _joint_at(built, "rod_slider", JOINT_REVOLUTE, "rod", "slider", pin, origins=origins)
    built.joints["slider_track"] = built.mechanism.add_joint(JOINT_PRISMATIC, built.bodies["frame"], built.bodies["slider"],
                                                             axis_a=(1, 0, 0), name="slider_track", value_at_assembly=pin[0])
    built.mechanism.set_drive(built.joints["ground_crank"], 90.0)
    built.outlines = [[("frame", (0, 0, 0)), ("crank", tip), ("slider", (0, 0, 0))]]
    built.traced = ("rod", (_sub(pin, tip)[0] / 2, _sub(pin, tip)[1] / 2, 0.0))
    return built


def gripper() -> Built:
    top, left, right = (0.0, 0.0, 30.0), (-40.0, 0.0, 0.0), (40.0, 0.0, 0.0)
    built = Built(Mechanism(), drive="plunger_slide", drive_range=(5.0, 45.0))
    origins = {"base": (0, 0, 0), "plunger": top, "link_left": top, "link_right": top, "jaw_left": left, "jaw_right": right}
    for name, origin in origins.items():
        built.bodies[name] = built.mechanism.add_body(name, origin, fixed=(name == "base"))
    y, x = (0, 1, 0), (1, 0, 0)
    built.joints["plunger_slide"] = built.mechanism.add_joint(JOINT_PRISMATIC, built.bodies["base"], built.bodies["plunger"],
                                                              axis_a=(0, 0, 1), name="plunger_slide", value_at_assembly=30.0)
    for side, jaw in (("left", left), ("right", right)):
        _joint_at(built, f"plunger_{side}", JOINT_REVOLUTE, "plunger", f"link_{side}", top, axis=y, origins=origins)
        _joint_at(built, f"link_jaw_{side}", JOINT_REVOLUTE, f"link_{side}", f"jaw_{side}", jaw, axis=y, origins=origins)
        built.joints[f"jaw_{side}_slide"] = built.mechanism.add_joint(JOINT_PRISMATIC, built.bodies["base"], built.bodies[f"jaw_{side}"],
                                                                      axis_a=x, name=f"jaw_{side}_slide", value_at_assembly=jaw[0])
    built.mechanism.set_drive(built.joints["plunger_slide"], 30.0)
    built.outlines = [[("jaw_left", (0, 0, 0)), ("plunger", (0, 0, 0)), ("jaw_right", (0, 0, 0))]]
    built.traced = ("jaw_right", (0.0, 0.0, 0.0))
    return built


MECHANISMS = {"fourbar": fourbar, "delta19": delta19, "slidercrank": slidercrank, "gripper": gripper}
