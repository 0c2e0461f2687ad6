"""The Panda part of report.md's sections 1 and 3: the experiment on the simulated arm."""

from __future__ import annotations

from ._report_text import _fmt, _markdown_table


def _arm_block(by: dict, arm: list | None, experiment: str) -> list:
    """The experiment's runs on the MuJoCo Panda beside the gantry's (rows of `panda.csv`)."""
    if arm is None:
        return [
            "**On the simulated Panda arm**: not run (MuJoCo is not installed: "
            '`pip install "visualservo[mujoco]"`).',
            "",
        ]
    rows = [r for r in arm if r["experiment"] == f"{experiment}_panda"]
    if not rows:
        return []
    table = []
    for r in rows:
        g = by.get((experiment, r["scheme"]))
        table.append(
            {
                "scheme": r["scheme"],
                "gantry: status": g["status"] if g else "-",
                "gantry: path ratio": _fmt(g["path_ratio"])
                if g and g["status"] == "converged"
                else "-",
                "Panda: status": r["status"],
                "Panda: time (s)": _fmt(r["time_s"], 1),
                "Panda: path ratio": _fmt(r["path_ratio"]) if r["status"] == "converged" else "-",
                "Panda: final error (mm)": _fmt(1000 * r["final_translation_error_m"], 1),
                "Panda: closest to a joint limit (1)": _fmt(r["min_joint_limit_distance"], 3),
            }
        )
    same = sum(by.get((experiment, r["scheme"]), {}).get("status") == r["status"] for r in rows)
    failed = [r for r in rows if r["status"] != "converged"]
    return [
        "**On the simulated Panda arm** (MuJoCo: the arm's dynamics, joint servos and limits; "
        "the camera 6 cm beyond the flange, the motion centred on the arm's home pose; the "
        "exact projections of the physics' true pose, POSIT refined for the 3D data; "
        "convergence and the final error checked on the true pose; `panda.csv`): the outcome "
        f"is the gantry's for {same} of {len(rows)} schemes"
        + (
            "; "
            + ", ".join(
                f"{r['scheme']} ends {r['status']} after {_fmt(r['time_s'], 1)} s" for r in failed
            )
            + " ('robot_singular': the smallest singular value of the arm's Jacobian fell "
            "below 1e-3: a singular arm configuration on the way)"
            if any(r["status"] == "robot_singular" for r in failed)
            else (
                "; " + ", ".join(f"{r['scheme']} ends {r['status']}" for r in failed)
                if failed
                else ""
            )
        )
        + ".",
        "",
        _markdown_table(table, list(table[0])),
        "",
    ]
