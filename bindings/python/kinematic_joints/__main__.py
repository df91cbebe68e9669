"""python3 -m kinematic_joints plot FILE --drive NAME=FROM:TO:STEP [--trace BODY[:X,Y,Z]] [--output PNG]

FILE is any mechanism file the library reads (.json, MJCF .xml, .urdf, .sdf), or one of the built-in
reference mechanisms (fourbar, delta19, slidercrank, gripper), which know their own drive range.
"""
import argparse
import os
import sys

import numpy

from ._native import KjError
from .mechanism import Mechanism
from .reference import MECHANISMS

NO_MATPLOTLIB = ("python3 -m kinematic_joints plot draws with matplotlib, which is not installed: "
                 "apt-get install python3-matplotlib, or pip install 'kinematic-joints[plot]'")


def _trace(m: Mechanism, text):
    if text is None:
        return None
    name, colon, point = text.partition(":")
    local = (0.0, 0.0, 0.0)
    if colon:
        try:
            local = tuple(float(c) for c in point.split(","))
        except ValueError:
            local = ()
        if len(local) != 3:
            raise ValueError(f"--trace {text}: expected BODY or BODY:X,Y,Z (mm, in the body's frame)")
    return m.find_body(name), local


def _open(args):
    """The mechanism, the drive's name and values, and the traced point."""
    if args.mechanism in MECHANISMS and not os.path.exists(args.mechanism):
        built = MECHANISMS[args.mechanism]()
        m = built.mechanism
        if args.drive is None:
            lower, upper = built.drive_range
            body, local = built.traced
            return m, built.drive, numpy.linspace(lower, upper, 181), _trace(m, args.trace) or (built.bodies[body], local)
    else:
        m = Mechanism.from_file(args.mechanism, args.keyframe)
        if m.import_notes:
            print(f"{args.mechanism}: the importer could not carry everything:\n{m.import_notes}", file=sys.stderr)
    if args.drive is None:
        raise ValueError(f"{args.mechanism}: give the joint to sweep, --drive NAME=FROM:TO:STEP")
    from .sweep import parse_drive

    name, values = parse_drive(args.drive)
    return m, name, values, _trace(m, args.trace)


def plot_command(args) -> int:
    try:
        import matplotlib  # noqa: F401  (checked before the sweep, not after it)
    except ImportError:
        print(NO_MATPLOTLIB, file=sys.stderr)
        return 1
    from .plot import draw
    from .sweep import sweep

    try:
        m, drive, values, trace = _open(args)
        output = args.output or os.path.splitext(os.path.basename(args.mechanism))[0] + ".png"
        result = sweep(m, drive, values, trace)
        summary = draw(result, output, os.path.basename(args.mechanism))
    except (KjError, ValueError, OSError) as error:
        print(f"python3 -m kinematic_joints plot: {error}", file=sys.stderr)
        return 2
    views = ", ".join(a + b for a, b in summary.projections)
    print(f"wrote {output}: {summary.solved} solved poses ({summary.skipped} not converged), views {views}")
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m kinematic_joints", description=__doc__.split("\n\n")[1])
    commands = parser.add_subparsers(dest="command", required=True)
    plot = commands.add_parser("plot", help="draw a mechanism swept through a drive's range")
    plot.add_argument("mechanism", metavar="FILE", help="mechanism file, or " + ", ".join(sorted(MECHANISMS)))
    plot.add_argument("--drive", help="NAME=FROM:TO:STEP, degrees or mm (built-in mechanisms have their own)")
    plot.add_argument("--trace", help="BODY or BODY:X,Y,Z: the point whose path is drawn (default: the link farthest "
                                      "from the ground, at the centre of its joints)")
    plot.add_argument("--output", help="picture to write, .png/.svg/.pdf (default: FILE's name with .png)")
    plot.add_argument("--keyframe", help="MJCF: start from this <key>")
    args = parser.parse_args(argv)
    return plot_command(args)


if __name__ == "__main__":
    sys.exit(main())
