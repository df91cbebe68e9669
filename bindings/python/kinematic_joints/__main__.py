"""python3 -m kinematic_joints plot fourbar|delta19|slidercrank|gripper --output FILE.png"""
import argparse
import sys

from .reference import MECHANISMS


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m kinematic_joints")
    commands = parser.add_subparsers(dest="command", required=True)
    plot = commands.add_parser("plot", help="write a PNG of a mechanism swept through its drive range")
    plot.add_argument("mechanism", choices=sorted(MECHANISMS))
    plot.add_argument("--output", required=True, help="PNG file to write")
    plot.add_argument("--steps", type=int, default=180)
    args = parser.parse_args(argv)
    from .plot import plot as draw

    solved = draw(args.mechanism, args.output, args.steps)
    print(f"wrote {args.output}: {args.mechanism}, {solved} solved poses")
    return 0


if __name__ == "__main__":
    sys.exit(main())
