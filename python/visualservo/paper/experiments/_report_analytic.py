"""Section 4 of report.md: the paper's closed forms against the runs."""

from __future__ import annotations


def _analytic_block(analytic: dict, summary: list | None = None) -> list:
    """Section 4: the paper's closed forms against the runs (numbers from summary.json)."""
    speed = analytic["rotation_speed"]
    tet = [r for r in speed if r["target"] == "tetrahedron"]
    sq = [r for r in speed if r["target"] == "square"]
    tet_err = max(r["relative_error"] for r in tet if r["predicted_rad_s"] > 1e-12)
    tet_half_turn = next(r["omega_rad_s"] for r in tet if r["theta_deg"] == 180.0)
    peak = max(tet, key=lambda r: r["omega_rad_s"])
    omegas = [r["omega_rad_s"] for r in sorted(tet, key=lambda r: r["theta_deg"])]
    top = omegas.index(max(omegas))
    rising = all(a < b for a, b in zip(omegas[:top], omegas[1 : top + 1]))
    falling = all(a > b for a, b in zip(omegas[top:], omegas[top + 1 :]))
    sq_half_turn = next(r["omega_rad_s"] for r in sq if r["theta_deg"] == 180.0)
    sq_small = next(r["relative_error"] for r in sq if r["theta_deg"] == 5.0)
    paths = analytic["paths"]
    sensed = {
        r["scheme"]: r["origin_line_deviation_mm"]
        for r in summary or []
        if r["experiment"] == "pixels_and_depth" and r["scheme"] in ("ibvs_depth", "points3d")
    }
    lines = [
        "## 4. The analytic results on the runs",
        "",
        "![analytic_rotation_speed.png](analytic_rotation_speed.png)",
        "",
        "**Section 2.3.2 / eq. (20), rotation speed of 3D-point features.** The first twist "
        "of the 3D-point law for a pure rotation theta of a 10 cm tetrahedron about a generic "
        "axis (`analytic_rotation_speed.csv`) has |omega| = lambda sin(theta) to a relative "
        f"{tet_err:.1e} at every angle tried"
        + (
            f": it grows up to theta = 90 deg (largest, {peak['omega_rad_s']:.3f} rad/s at "
            f"{peak['theta_deg']:g} deg), falls after it"
            if rising and falling
            else ", but it does not rise to 90 deg and fall after it"
        )
        + (
            f", and at theta = 180 deg the camera does not rotate ({tet_half_turn:.1e} rad/s), "
            "as the paper says. The camera therefore accelerates and then decelerates on any "
            "rotation beyond 90 deg."
            if tet_half_turn < 1e-9
            else f"; at theta = 180 deg it still rotates at {tet_half_turn:.3g} rad/s."
        ),
        "",
        "**Eq. (20) is not exact for the square (a finding of this reproduction).** The paper "
        "lists the square among the targets for which eq. (20) holds for every rotation; its "
        "derivation needs sum_i p_i p_i^t = alpha I (eq. 52), which holds for the tetrahedron "
        "and the cube but not for the square (diag(c, c, 0)). On the same task the square's "
        f"|omega| departs from lambda sin(theta) by {sq_small:.1e} (relative) at 5 deg and "
        f"is {sq_half_turn:.3f} rad/s instead of 0 at 180 deg. Eq. (20) is exact for the "
        "square only for rotations about its normal or about an axis in its plane: the tests "
        "`AnalyticScrew.Eq20ForTheSquareOnlyForSpecialAxes` (C++) and "
        "`test_exact_screw_square_only_for_axes_normal_to_or_in_its_plane` (Python) show it.",
        "",
        "![analytic_predicted_paths.png](analytic_predicted_paths.png)",
        "",
        "**Eq. (11), the centroid on a straight line.** On the Table 1 task, free-flying and "
        "noise-free (so that only the discrete-time integration departs from the continuous "
        "closed form), the object centroid in the camera frame stays within "
        + ", ".join(
            f"{paths[s]['line_deviation_mm']:.2f} mm ({s})"
            for s in ("ibvs_depth", "points3d", "pose_fp")
            if s in paths
        )
        + " of the straight segment from its start to its goal, against "
        f"{paths['ibvs']['line_deviation_mm']:.1f} mm for image points. (With the sensor of "
        "the paper's experiment, POSIT on 1-px pixels, the same deviation is the "
        "`origin_line_deviation_mm` column of `summary.csv`"
        + (
            ": " + ", ".join(f"{v:.2f} mm ({k})" for k, v in sensed.items()) + ", set by the "
            "pose noise.)"
            if sensed
            else ".)"
        ),
        "",
    ]
    fp = paths.get("pose_fp")
    if fp:
        lines += [
            "**Eqs. (26) and (35), the pose in F_p.** The simulated object position in the "
            "camera frame stays within "
            f"{fp['max_position_error_mm']:.2f} mm of eq. (26) and the simulated camera "
            f"position within {fp['max_camera_error_mm']:.2f} mm of eq. (35) along the whole "
            "run (the closed forms are continuous-time; the simulation holds each twist over "
            f"dt = {1000 * analytic.get('dt', 0.04):g} ms).",
            "",
        ]
    return lines
