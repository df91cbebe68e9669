"""python3 -m kinematic_joints plot on mechanism files: what it solves and draws, checked against the
files' geometry, and its messages."""
import math
import os
import subprocess
import sys

import numpy
import pytest

import kinematic_joints as kj
from kinematic_joints.__main__ import main
from kinematic_joints.sweep import parse_drive, sweep

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "..", "examples", "mechanisms")


def example(name):
    return os.path.join(EXAMPLES, name + ".json")


def test_drive_ranges_parse_with_the_end_included_and_refuse_nonsense():
    name, values = parse_drive("ground_crank=0:360:90")
    assert name == "ground_crank" and list(values) == [0, 90, 180, 270, 360]
    for bad in ("ground_crank", "ground_crank=0:360", "ground_crank=0:360:0", "ground_crank=0:360:-5", "x=a:b:c"):
        with pytest.raises(ValueError, match="--drive"):
            parse_drive(bad)


def test_a_fourbar_sweep_traces_its_coupler_with_the_links_lengths_kept():
    m = kj.Mechanism.from_file(example("fourbar"))
    result = sweep(m, "ground_crank", numpy.arange(0, 361, 10))
    assert len(result.poses) == 37 and result.skipped == 0
    # The ground pivots of the file: the crank's at the origin, the rocker's at (200, 0).
    assert sorted(tuple(numpy.round(p, 9)) for p in result.fixed_pivots) == [(0, 0, 0), (200, 0, 0)]
    assert sorted(result.body_names[b] for b in result.link_points) == ["coupler", "crank", "rocker"]
    # The traced point is the coupler's centre: half way between its pins, 90 from each, on every pose.
    coupler = m.find_body("coupler")
    pins = result.link_points[coupler]
    for poses, point in zip(result.poses, result.traced):
        ends = [kj.sweep.world_point(poses, coupler, p) for p in pins]
        assert math.dist(ends[0], ends[1]) == pytest.approx(180.0, abs=1e-9)
        assert math.dist(point, ends[0]) == pytest.approx(90.0, abs=1e-9)
    # A full crank turn closes the coupler curve.
    assert math.dist(result.traced[0], result.traced[-1]) < 1e-6


@pytest.mark.parametrize("name, drive, views, sliders", [
    ("fourbar", "ground_crank=0:360:15", [("x", "y")], 0),
    ("slidercrank", "ground_crank=0:360:15", [("x", "y")], 1),
    ("gripper", "plunger_slide=5:45:5", [("x", "z")], 3),
    ("delta19", "motor_0=-20:40:5", [("x", "y"), ("x", "z"), ("y", "z")], 1),
])
def test_plot_draws_each_file_in_the_views_it_spans(tmp_path, name, drive, views, sliders, capsys):
    output = tmp_path / (name + ".png")
    assert main(["plot", example(name), "--drive", drive, "--output", str(output)]) == 0
    assert f"wrote {output}" in capsys.readouterr().out
    import matplotlib.image

    picture = matplotlib.image.imread(str(output))
    colours = {tuple(numpy.round(px[:3], 1)) for px in picture.reshape(-1, picture.shape[-1])[::7]}
    assert len(colours) > 20, "a picture of a few colours: links, pivots and the colour key were not drawn"
    m = kj.Mechanism.from_file(example(name))
    joint, values = parse_drive(drive)
    from kinematic_joints.plot import draw

    summary = draw(sweep(m, joint, values), str(tmp_path / "again.png"), name)
    assert summary.projections == views and summary.sliders == sliders and summary.skipped == 0
    # Over the first pose, the library's debug-draw data of that pose, every segment of it; nothing open.
    first = kj.Mechanism.from_file(example(name))
    first.set_drive(first.find_joint(joint), float(values[0]))
    first.solve()
    assert summary.drawn_segments == len(first.debug_draw(connectors=False, labels=False).segments) > 0
    assert summary.open_joints == 0


def test_plot_traces_a_chosen_point_and_names_unknown_bodies_and_joints(tmp_path, capsys):
    output = str(tmp_path / "crank.png")
    assert main(["plot", example("fourbar"), "--drive", "ground_crank=0:90:30", "--trace", "crank:60,0,0", "--output", output]) == 0
    assert main(["plot", example("fourbar"), "--drive", "no_such_joint=0:90:30", "--output", output]) == 2
    said = capsys.readouterr().err
    assert "no_such_joint" in said and "the joints: ground_crank, crank_coupler, coupler_rocker, rocker_ground" in said
    assert main(["plot", example("fourbar"), "--drive", "ground_crank=0:90:30", "--trace", "crank:1,2", "--output", output]) == 2
    assert "BODY:X,Y,Z" in capsys.readouterr().err
    assert main(["plot", example("fourbar"), "--output", output]) == 2
    assert "--drive NAME=FROM:TO:STEP" in capsys.readouterr().err


def test_plot_of_a_built_in_mechanism_needs_no_drive(tmp_path):
    assert main(["plot", "slidercrank", "--output", str(tmp_path / "s.png")]) == 0


def test_without_matplotlib_plot_says_so_in_one_sentence(tmp_path):
    script = ("import sys; sys.modules['matplotlib'] = None\n"
              "from kinematic_joints.__main__ import main\n"
              f"sys.exit(main(['plot', {example('fourbar')!r}, '--drive', 'ground_crank=0:90:30']))")
    package = os.path.dirname(os.path.dirname(os.path.abspath(kj.__file__)))
    environment = dict(os.environ, PYTHONPATH=package)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path, env=environment)
    assert done.returncode == 1
    assert done.stderr.strip().count("\n") == 0 and "matplotlib, which is not installed" in done.stderr
    assert "Traceback" not in done.stderr and not os.listdir(tmp_path)


def test_plot_shows_a_rocker_near_its_limit(tmp_path):
    m = kj.Mechanism.from_file(example("fourbar"))
    rocker = m.find_joint("rocker_ground")
    m.set_drive(m.find_joint("ground_crank"), 0.0)
    m.solve()
    value = m.joint_value(rocker)  # at the sweep's first pose: 2 degrees from its lower limit, 1/51 of the range
    m.set_limits(rocker, (value - 2.0, value + 100.0))
    from kinematic_joints.plot import draw

    summary = draw(sweep(m, "ground_crank", numpy.arange(0, 31, 10)), str(tmp_path / "near.png"), "fourbar")
    assert summary.near_limit_joints == 1
