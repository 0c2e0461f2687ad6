"""Command line: ``visualservo <command>`` (also ``python -m visualservo <command>``)."""

from __future__ import annotations

import argparse
import json
import sys


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``visualservo`` console script."""
    from . import __version__

    parser = argparse.ArgumentParser(prog="visualservo", description=__doc__)
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    demo = commands.add_parser(
        "demo", help="a servo run as a GIF (camera view and path), and the paper's tasks"
    )
    demo.add_argument("--out", default="figures", help="output folder (default: figures)")
    demo.add_argument("--seed", type=int, default=0, help="pixel-noise seed")
    benchmark = commands.add_parser(
        "benchmark",
        help="every scheme on the classic problem tasks (Chaumette 1998, Gans et al. 2003, "
        "Tables 1 and 2), free-flying and on the robots; scoreboard table, figure and report",
    )
    benchmark.add_argument("--schemes", nargs="+", help="schemes (default: all)")
    benchmark.add_argument("--tasks", nargs="+", help="tasks (default: all)")
    benchmark.add_argument(
        "--platforms",
        nargs="+",
        help="free, gantry, pa10 (default: all three), panda_mujoco (the MuJoCo Panda)",
    )
    benchmark.add_argument("--out", default="benchmark", help="output folder (default: benchmark)")
    benchmark.add_argument(
        "--seeds",
        type=int,
        default=20,
        help="seeded perturbed variants per task and perturbation (default 20; 0: none)",
    )
    campaign = commands.add_parser(
        "campaign",
        help="run a declarative Monte Carlo campaign (TOML spec); Parquet results, summary "
        "with intervals, figures and report",
    )
    campaign.add_argument("spec", help="the campaign's TOML file (see examples/campaign.toml)")
    campaign.add_argument("--out", required=True, help="output folder (resumable)")
    campaign.add_argument(
        "--scheduler", help="address of a Dask scheduler (e.g. tcp://10.0.0.1:8786)"
    )
    campaign.add_argument(
        "--workers",
        type=int,
        help="local threads (default: one per core), or C++ threads per Dask task",
    )
    campaign.add_argument("--chunk-size", type=int, help="runs per chunk (default: the spec's)")
    campaign.add_argument("--no-progress", action="store_true", help="no progress bar")
    reproduce = commands.add_parser(
        "reproduce",
        help="run the paper's Section 4 experiments and sweeps; write figures "
        "(PNG, SVG), summary.csv, summary.json and report.md",
    )
    reproduce.add_argument(
        "--out", default="reproduction", help="output folder (default: reproduction)"
    )
    reproduce.add_argument(
        "--quick", action="store_true", help="a fast subset: fewer sweep values, one noise seed"
    )
    reproduce.add_argument(
        "--no-progress", action="store_true", help="do not draw the progress display"
    )
    track = commands.add_parser(
        "track",
        help="detect a marker or dots in every frame of a video; write the pose, the error and "
        "the twist a scheme would command (track.csv) and an annotated video",
    )
    track.add_argument("video", help="video file (anything cv2.VideoCapture opens)")
    track.add_argument("--camera", required=True, help="OpenCV YAML/XML or ROS camera_info file")
    track.add_argument(
        "--target",
        required=True,
        help="aruco:DICT:ID:SIDE (e.g. aruco:DICT_4X4_50:7:0.08) or dots:FILE",
    )
    track.add_argument("--scheme", default="pbvs", help="monocular scheme (default pbvs)")
    track.add_argument(
        "--desired",
        default=None,
        help="desired pose: an image of the target, a .npy (4, 4) or x,y,z,rx,ry,rz "
        "(default: the first frame's pose)",
    )
    track.add_argument("--out", default="track", help="output folder (default: track)")
    track.add_argument("--gain", type=float, default=0.5, help="lambda (1/s)")
    track.add_argument("--max-frames", type=int, default=None, help="stop after N frames")
    track.add_argument(
        "--prior",
        default=None,
        help="dots: the first frame's pose x,y,z,rx,ry,rz or a (4, 4) .npy/text file, or its "
        "dots' pixels (n, 2) file in model order; resolves a symmetric model's order",
    )
    calibrate = commands.add_parser(
        "calibrate",
        help="camera intrinsics from images of a chessboard or ChArUco board; write the OpenCV "
        "YAML (camera.yaml), per-image errors (calibration.json) and a coverage figure",
    )
    calibrate.add_argument("images", nargs="+", help="image files of the board")
    calibrate.add_argument(
        "--board",
        required=True,
        help="chessboard:COLSxROWS:SQUARE (inner corners, metres) or "
        "charuco:COLSxROWS:SQUARE:MARKER[:DICT] (squares, metres)",
    )
    calibrate.add_argument(
        "--model",
        choices=("plumb_bob", "radial2", "rational"),
        default="plumb_bob",
        help="distortion model (default plumb_bob: k1, k2, p1, p2, k3)",
    )
    calibrate.add_argument("--out", default="calibration", help="output folder")
    from .ros2 import _cli as ros2_cli

    ros2_cli.add_parser(commands)
    from .sim import _arm_cli

    _arm_cli.add_parser(commands)
    args = parser.parse_args(argv)
    if args.command == "ros2":
        return ros2_cli.main(args)
    if args.command == "calibrate":
        from .perception._calibrate_command import run_calibrate

        return run_calibrate(args.images, args.board, args.model, args.out)
    if args.command == "demo":
        from . import demo as demo_module

        try:
            summary = demo_module.run(args.out, seed=args.seed)
        except _USER_ERRORS as error:  # --out an existing file, unwritable, ...
            parser.error(str(error))
        print(json.dumps(summary, indent=2))
        print(f"wrote {args.out}/servo_run.gif, {args.out}/demo.png and {args.out}/demo.json")
    elif args.command == "benchmark":
        from . import perturbations, tasks

        schemes = args.schemes or tasks.SCHEMES
        perturbed = partitioned = None
        try:
            if args.seeds < 0:
                raise ValueError(f"--seeds: must be >= 0, got {args.seeds}")
            rows = tasks.run(
                schemes=schemes, tasks=args.tasks, platforms=args.platforms or tasks.PLATFORMS
            )
            if args.seeds > 0:
                perturbed = perturbations.run_perturbed(schemes, args.tasks, seeds=args.seeds)
                partitioned = perturbations.partitioned_lateral_offset()
        except ValueError as error:
            parser.error(str(error))
        files = tasks.write_report(rows, args.out, perturbed=perturbed, partitioned=partitioned)
        solved = sum(r["converged"] for r in rows)
        print(f"{solved} of {len(rows)} runs converged; wrote {', '.join(files)} to {args.out}")
    elif args.command == "campaign":
        from . import campaign as campaign_module

        try:
            done = campaign_module.main_run(
                args.spec,
                args.out,
                scheduler=args.scheduler,
                workers=args.workers,
                progress=not args.no_progress,
                chunk_size=args.chunk_size,
            )
        except _USER_ERRORS as error:
            print(f"visualservo campaign: error: {error}", file=sys.stderr)
            return 2
        frame = done["frame"]
        print(
            f"{len(frame)} runs, {int(frame['converged'].sum())} converged, in "
            f"{done['elapsed_s']:.1f} s; wrote {args.out}/chunks/*.parquet, "
            + ", ".join(done["files"])
        )
    elif args.command == "track":
        from .imaging.track import track_video

        try:
            rows = track_video(
                args.video,
                args.camera,
                args.target,
                args.scheme,
                desired=args.desired,
                out=args.out,
                gain=args.gain,
                max_frames=args.max_frames,
                prior=args.prior,
            )
        except _USER_ERRORS as error:
            parser.error(str(error))  # exits 2
        found = sum(1 for r in rows if r["valid"])
        ambiguous = sum(1 for r in rows if r["state"] == "ambiguous")
        if ambiguous and not found:
            parser.error(
                f"the dot model is symmetric: {ambiguous} frames fit several orders of its dots "
                "with different poses, so nothing was commanded (rows in "
                f"{args.out}/track.csv); pass --prior with the first frame's pose "
                "(x,y,z,rx,ry,rz or a .npy) or its dots' pixels"
            )
        print(
            f"{len(rows)} frames, target found in {found}; wrote {args.out}/track.csv and "
            f"{args.out}/annotated.avi"
        )
    elif args.command == "arm":
        return _arm_cli.main(args)
    elif args.command == "reproduce":
        from .paper import experiments

        try:
            result = experiments.reproduce(
                args.out, quick=args.quick, progress=None if args.no_progress else _progress
            )
        except _USER_ERRORS as error:  # --out an existing file, unwritable, ...
            parser.error(str(error))
        for row in result["summary"]:
            print(
                f"{row['experiment']:>22} {row['scheme']:<22} {row['status']:<20} "
                f"path ratio {row['path_ratio']:6.2f}"
            )
        print(
            f"wrote {len(result['files'])} files to {args.out} in {result['elapsed_s']:.1f} s; "
            f"see {args.out}/report.md"
        )
    return 0


# What a user's input can cause (a missing or unreadable file, an --out that is a file, a
# spec value of the wrong type): printed as one line, exit status 2, never a traceback.
_USER_ERRORS = (ValueError, TypeError, OSError, ConnectionError, ImportError)


def _progress(done: int, total: int, message: str) -> None:
    """A one-line progress bar on stderr (redrawn in place on a terminal)."""
    width = 30
    filled = int(round(width * done / total)) if total else width
    line = f"[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {message}"
    if sys.stderr.isatty():
        sys.stderr.write("\r\033[K" + line + ("\n" if done == total else ""))
    else:
        sys.stderr.write(line + "\n")
    sys.stderr.flush()


if __name__ == "__main__":
    sys.exit(main())
