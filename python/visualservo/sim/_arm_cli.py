"""``visualservo arm``: a servo task on a MuJoCo arm; its figures, GIF and recording."""

from __future__ import annotations

import math
import os
import sys

from . import arm_demo

EXTRA = 'pip install "visualservo[mujoco]"'


def add_parser(commands) -> None:
    """Add the ``arm`` subcommand to the ``argparse`` subparsers ``commands``."""
    arm = commands.add_parser(
        "arm",
        help="servo a simulated arm (MuJoCo physics and rendering) from its camera's images; "
        "write its figures (PNG, SVG), a GIF and the Parquet recording",
    )
    arm.add_argument("--scheme", default="ibvs", choices=arm_demo.SCHEMES, help="default ibvs")
    arm.add_argument("--target", default="dots", choices=arm_demo.TARGETS, help="default dots")
    arm.add_argument("--arm", default="panda", choices=arm_demo.ARMS, help="default panda")
    arm.add_argument(
        "--configuration",
        default="eye_in_hand",
        choices=arm_demo.CONFIGURATIONS,
        help="default eye_in_hand",
    )
    arm.add_argument("--out", default="arm", help="output folder (default: arm)")
    arm.add_argument("--gain", type=float, default=1.0, help="lambda (1/s, default 1)")
    arm.add_argument("--rate", type=float, default=25.0, help="loop rate (Hz, default 25)")
    arm.add_argument("--max-time", type=float, default=12.0, help="time limit (s, default 12)")
    arm.add_argument(
        "--no-gif", action="store_true", help="no animation (a faster run: nothing filmed)"
    )


def main(args) -> int:
    """Run the ``arm`` subcommand of the parsed ``args``; the exit code (2: a user error)."""
    out = args.out
    try:
        if os.path.exists(out) and not os.path.isdir(out):
            raise ValueError(f"--out: {out!r} exists and is not a folder")
        for name in ("gain", "rate", "max_time"):
            value = getattr(args, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"--{name.replace('_', '-')}: expected a number > 0, got {value}")
        try:
            from .mujoco import _gl

            _gl.import_mujoco()
        except ImportError:
            raise ImportError(f"the arm needs MuJoCo, which is not installed: {EXTRA}") from None
        os.makedirs(out, exist_ok=True)
        record = os.path.join(out, "run.parquet")
        run = arm_demo.run_arm(
            args.scheme,
            args.target,
            args.arm,
            args.configuration,
            gain=args.gain,
            rate=args.rate,
            max_time=args.max_time,
            record=record,
            film_every=0 if args.no_gif else 3,
        )
        files = arm_demo.write_run(run, out) + [record]
    except (ValueError, ImportError, RuntimeError) as error:
        print(f"visualservo arm: error: {error}", file=sys.stderr)
        return 2
    result = run.result
    t_err, r_err = run.final_errors
    print(
        f"status: {result.status} ({result.iterations} cycles, {result.history[-1].t:.2f} s; "
        f"{args.arm}, {args.configuration}, {args.target}, {args.scheme})"
    )
    print(f"final true pose error: {t_err * 1e3:.3f} mm, {math.degrees(r_err):.3f} deg")
    names = ", ".join(os.path.basename(f) for f in files)
    print(f"wrote {names} to {out}")
    return 0
