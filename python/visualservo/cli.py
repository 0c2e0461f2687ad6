"""Command line: ``visualservo <command>`` (also ``python -m visualservo <command>``)."""

from __future__ import annotations

import argparse
import json
import sys


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``visualservo`` console script."""
    parser = argparse.ArgumentParser(prog="visualservo", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    demo = commands.add_parser("demo", help="project the paper's tasks; write figures and numbers")
    demo.add_argument("--out", default="figures", help="output folder (default: figures)")
    demo.add_argument("--seed", type=int, default=0, help="pixel-noise seed")
    commands.add_parser("bench", help="print speed figures of the loop, the control path, "
                        "simulate, simulate_many and pose estimation")
    args = parser.parse_args(argv)
    if args.command == "demo":
        from . import demo as demo_module

        summary = demo_module.run(args.out, seed=args.seed)
        print(json.dumps(summary, indent=2))
        print(f"wrote {args.out}/demo.png and {args.out}/demo.json")
    elif args.command == "bench":
        from . import bench

        bench.run()
    return 0


if __name__ == "__main__":
    sys.exit(main())
