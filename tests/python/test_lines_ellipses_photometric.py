"""Bindings of the line, ellipse and photometric features."""

import numpy as np
import pytest
import visualservo as vs


def moved(cTo, xi, h):
    return vs.inverse(vs.exp_twist(np.asarray(xi), h)) @ cTo


def fd_check(s_of, L, cTo, xi, h=1e-6):
    fd = (s_of(moved(cTo, xi, h)) - s_of(moved(cTo, xi, -h))) / (2 * h)
    Lxi = L @ xi
    return np.max(np.abs(fd - Lxi)) / (1 + np.max(np.abs(Lxi)))


def lines_target():
    lines = np.vstack([vs.targets.square_lines(0.2), [[-0.1, -0.1, 0.05, 0.1, 0.1, -0.05]]])
    return lines


def test_line_projection_and_interaction_fd():
    rng = np.random.default_rng(1)
    dTo = vs.pose([0.0, 0.0, 0.6], [0.1, 0.0, 0.0])
    cTo = vs.pose([0.03, -0.02, 0.7], [0.0, 0.3, 0.4])
    f = vs.LineFeatures()
    f.set_desired_from_lines(vs.transform_lines(dTo, lines_target()))
    f.update_from_lines(vs.transform_lines(cTo, lines_target()))
    rt, planes = vs.project_lines(vs.transform_lines(cTo, lines_target()))
    # Independent check of the image lines: the projections of the 3D points lie on them.
    lc = vs.transform_lines(cTo, lines_target())
    for (rho, theta), row in zip(rt, lc):
        for p in (row[:3], row[3:], 0.3 * row[:3] + 0.7 * row[3:]):
            x, y = p[:2] / p[2]
            assert x * np.cos(theta) + y * np.sin(theta) == pytest.approx(rho, abs=1e-12)
    assert f.value.shape == (10,) and f.interaction_matrix.shape == (10, 6)

    def s_of(T):
        g = vs.LineFeatures()
        g.set_desired_from_lines(vs.transform_lines(dTo, lines_target()))
        g.update_from_lines(vs.transform_lines(T, lines_target()))
        return g.value

    for _ in range(3):
        assert fd_check(s_of, f.interaction_matrix, cTo, rng.uniform(-1, 1, 6)) < 1e-6
    g = vs.LineFeatures("desired")
    g.set_desired(*vs.project_lines(vs.transform_lines(dTo, lines_target())))
    g.update(rt, planes)
    assert np.allclose(g.error, f.error, atol=1e-12)
    assert repr(g) == "LineFeatures(lines=5, interaction='desired')"


def test_line_value_errors():
    f = vs.LineFeatures()
    with pytest.raises(ValueError, match="lines_d"):
        f.set_desired_from_lines([[0, 0, 0.5, 0, 0, 0.9]])  # through the optical centre
    with pytest.raises(ValueError, match="rho_theta"):
        f.set_desired(np.zeros((2, 3)), np.zeros((2, 4)))
    with pytest.raises(ValueError, match="planes"):
        f.set_desired([[0.1, 0.2]], [[0.0, 0.0, 1.0, 0.0]])  # D = 0
    with pytest.raises(ValueError, match="update"):
        f.update([[0.1, 0.2]], [[0.0, 0.0, 1.0, -0.5]])
    with pytest.raises(TypeError):
        f.update_from_lines()


def test_ellipse_projection_and_interaction_fd():
    rng = np.random.default_rng(2)
    circles = vs.targets.circle_pair(tilt=0.4)
    dTo = vs.pose([0.0, 0.0, 0.6], [0.1, 0.0, 0.0])
    cTo = vs.pose([0.03, -0.02, 0.7], [0.0, 0.3, 0.4])
    cc = vs.transform_circles(cTo, circles)
    e, planes = vs.project_circles(cc)
    # Independent check: points of the circle satisfy the ellipse equation
    # (p - c)^t N^-1 (p - c) = 4 with N = [[n20, n11], [n11, n02]].
    for (xg, yg, n20, n11, n02), row in zip(e, cc):
        n = row[3:6]
        u = np.cross(n, [1.0, 0.0, 0.0])
        u /= np.linalg.norm(u)
        w = np.cross(n, u)
        N = np.array([[n20, n11], [n11, n02]])
        for t in np.linspace(0, 2 * np.pi, 7):
            p = row[:3] + row[6] * (np.cos(t) * u + np.sin(t) * w)
            d = p[:2] / p[2] - [xg, yg]
            assert d @ np.linalg.solve(N, d) == pytest.approx(4.0, rel=1e-9)
    f = vs.EllipseFeatures()
    f.set_desired_from_circles(vs.transform_circles(dTo, circles))
    f.update(e, planes)
    assert f.dimension == 10 and np.linalg.matrix_rank(f.interaction_matrix) == 6

    def s_of(T):
        g = vs.EllipseFeatures()
        g.set_desired_from_circles(vs.transform_circles(dTo, circles))
        g.update_from_circles(vs.transform_circles(T, circles))
        return g.value

    for _ in range(3):
        assert fd_check(s_of, f.interaction_matrix, cTo, rng.uniform(-1, 1, 6)) < 1e-6


def test_edge_on_circle_is_value_error():
    f = vs.EllipseFeatures()
    edge_on = np.array([[0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.05]])
    with pytest.raises(ValueError, match="circles_d.*edge-on"):
        f.set_desired_from_circles(edge_on)
    with pytest.raises(ValueError, match="circles_c.*edge-on"):
        vs.project_circles(edge_on)
    f.set_desired_from_circles(
        vs.transform_circles(vs.pose([0, 0, 0.5], [0, 0, 0]), vs.targets.circle(0.05))
    )
    with pytest.raises(ValueError, match="ellipses.*degenerate"):
        f.update([[0.0, 0.0, 0.01, 0.0, 0.0]], [[0.0, 0.0, 2.0]])


def smooth_texture(rows=300, cols=400):
    y, x = np.mgrid[0:rows, 0:cols]
    x = 0.8 * (x + 0.5) / cols
    y = 0.6 * (y + 0.5) / rows
    return (
        0.5
        + 0.15 * np.sin(2 * np.pi * x / 0.13 + 0.3) * np.cos(2 * np.pi * y / 0.17)
        + 0.1 * np.sin(2 * np.pi * (x + 0.6 * y) / 0.07)
        + 0.1 * np.cos(2 * np.pi * (0.4 * x - y) / 0.2 + 1.0)
    )


CAMERA = vs.Camera(200.0, 200.0, 79.5, 59.5, width=160, height=120)
DESIRED = vs.pose([0.0, 0.0, 0.5], [0.05, -0.04, 0.1])


def test_textured_plane_render_matches_homography():
    ramp = np.add.outer(1000.0 * np.arange(50), np.arange(80.0))
    plane = vs.TexturedPlane(ramp, 0.8, 0.5, background=-1.0)
    img = plane.render(CAMERA, DESIRED)
    assert img.shape == (120, 160) and img.dtype == np.float64
    # Independent: intersect the ray of pixel (u, v) with the plane with numpy.
    oTc = vs.inverse(DESIRED)
    for v, u in [(0, 0), (60, 80), (119, 159), (30, 100)]:
        ray = oTc[:3, :3] @ np.linalg.solve(vs.Camera.K.fget(CAMERA), [u, v, 1.0])
        t = -oTc[2, 3] / ray[2]
        p = oTc[:3, 3] + t * ray
        col, row = (p[0] + 0.4) * 80 / 0.8 - 0.5, (p[1] + 0.25) * 50 / 0.5 - 0.5
        assert img[v, u] == pytest.approx(col + 1000 * row, abs=1e-6)
    assert plane.coverage(CAMERA, DESIRED) == 1.0
    abc = vs.TexturedPlane.inverse_depth_plane(DESIRED)
    assert abc @ [0.0, 0.0, 1.0] == pytest.approx(
        1 / (DESIRED[:3, 2] @ DESIRED[:3, 3]) * DESIRED[2, 2]
    )
    with pytest.raises(ValueError, match="texture"):
        vs.TexturedPlane(np.zeros((0, 3)), 1.0, 1.0)
    with pytest.raises(ValueError, match="width"):
        vs.TexturedPlane(ramp, -1.0, 1.0)


def test_photometric_features_binding():
    plane = vs.TexturedPlane(smooth_texture(1200, 1600), 0.8, 0.6, 0.5)
    f = vs.PhotometricFeatures(CAMERA, border=2, interaction="current")
    f.set_desired(plane.render(CAMERA, DESIRED), vs.TexturedPlane.inverse_depth_plane(DESIRED))
    cTo = moved(DESIRED, [0.2, -0.1, 0.3, 0.1, 0.2, -0.3], 0.02)
    f.update(plane.render(CAMERA, cTo), vs.TexturedPlane.inverse_depth_plane(cTo))
    L = f.interaction_matrix
    assert L.shape == (156 * 116, 6)
    assert np.allclose(f.normal_matrix, L.T @ L, rtol=1e-10)
    assert np.allclose(f.projected_error, L.T @ f.error, rtol=1e-10, atol=1e-12)
    xi = np.array([0.3, -0.2, 0.5, -0.4, 0.1, 0.6])
    h = 1e-4

    def s_of(T):
        return plane.render(CAMERA, T)[2:-2, 2:-2].ravel()

    fd = (s_of(moved(cTo, xi, h)) - s_of(moved(cTo, xi, -h))) / (2 * h)
    assert np.linalg.norm(fd - L @ xi) / np.linalg.norm(L @ xi) < 0.02
    with pytest.raises(ValueError, match="image.*gradient"):
        f.set_desired(np.full((120, 160), 0.3), [0.0, 0.0, 2.0])
    with pytest.raises(ValueError, match="image"):
        f.update(np.ones((100, 160)), [0.0, 0.0, 2.0])
    with pytest.raises(ValueError, match="plane"):
        f.update(np.ones((120, 160)), [0.0, 2.0])
    with pytest.raises(ValueError, match="border"):
        vs.PhotometricFeatures(CAMERA, border=0)
    # A constant current image: no gradient, the features are undefined (DegenerateFeature, a
    # ValueError; a status during a run), no value, no NaN.
    with pytest.raises(vs.DegenerateFeature, match="^image: has no gradient"):
        f.update(np.full((120, 160), 0.3), [0.0, 0.0, 2.0])
    assert not f.has_value and np.all(np.isfinite(f.error))


def test_simulate_photometric_converges_subpixel_and_statuses():
    plane = vs.TexturedPlane(smooth_texture(), 0.8, 0.6, 0.5)
    cTo = vs.pose([0.0, 0.0, 0.5], [0, 0, 0]) @ vs.pose([0.02, -0.015, 0.03], [0.03, -0.02, 0.08])
    r = vs.simulate_photometric(CAMERA, plane, cTo, DESIRED)
    assert r.status == "converged" and r.converged
    assert r.corner_error_px < 0.05
    assert r.cost_history.shape == (r.iterations,) and r.twists.shape == (r.iterations, 6)
    assert np.all(np.isfinite(r.twists))
    assert "PhotometricResult(status='converged'" in repr(r)
    away = vs.pose([0.6, 0.0, 0.5], [0, 0, 0])
    assert vs.simulate_photometric(CAMERA, plane, away, DESIRED).status == "left_field_of_view"
    r = vs.simulate_photometric(CAMERA, plane, cTo, DESIRED, max_iterations=2)
    assert r.status == "max_time" and np.isfinite(r.translation_error)
    with pytest.raises(ValueError, match="mu"):
        vs.simulate_photometric(CAMERA, plane, cTo, DESIRED, mu=-1.0)
    with pytest.raises(ValueError, match="cdTo"):
        vs.simulate_photometric(CAMERA, plane, cTo, np.eye(3))
    with pytest.raises(ValueError, match="image.*gradient"):
        flat = vs.TexturedPlane(np.full((10, 10), 0.2), 0.8, 0.6, 0.2)
        vs.simulate_photometric(CAMERA, flat, cTo, DESIRED)


def test_rendered_disc_moments_match_the_ellipse_feature():
    from visualservo import shape_rendering

    camera = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    cc = vs.transform_circles(
        vs.pose([0.02, -0.01, 0.5], [0.5, 0.3, 0.2]), vs.targets.circle_pair(0.04, 0.15)
    )
    ellipses, _ = vs.project_circles(cc)
    for k in range(2):
        img = shape_rendering.render_circles(camera, cc[k : k + 1]).astype(float) / 255
        v, u = np.mgrid[0 : img.shape[0], 0 : img.shape[1]]
        a = img.sum()
        ug, vg = (img * u).sum() / a, (img * v).sum() / a
        mu20 = (img * (u - ug) ** 2).sum() / a
        mu02 = (img * (v - vg) ** 2).sum() / a
        xg, yg, n20, n11, n02 = ellipses[k]
        # Centroid within 0.05 px, normalised moments within 2 % (pixel = 500 x normalized).
        assert abs(ug - (500 * xg + 320)) < 0.05 and abs(vg - (500 * yg + 240)) < 0.05
        assert mu20 == pytest.approx(500**2 * n20, rel=0.02)
        assert mu02 == pytest.approx(500**2 * n02, rel=0.02)


def test_rendered_lines_lie_on_the_image_lines():
    from visualservo import shape_rendering

    camera = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    lc = vs.transform_lines(
        vs.pose([0.01, 0.0, 0.5], [0.2, -0.1, 0.4]), vs.targets.square_lines(0.2)
    )
    img = shape_rendering.render_lines(camera, lc, thickness=1)
    rt, _ = vs.project_lines(lc)
    v, u = np.nonzero(img > 128)
    x, y = (u - 320.0) / 500, (v - 240.0) / 500
    dist = np.min(
        np.abs(np.cos(rt[:, 1]) * x[:, None] + np.sin(rt[:, 1]) * y[:, None] - rt[:, 0]), axis=1
    )
    assert len(u) > 500 and np.max(dist) * 500 < 1.0  # every lit pixel within 1 px of a line
    with pytest.raises(ValueError, match="lines_c"):
        shape_rendering.render_lines(camera, np.zeros((2, 5)))
    with pytest.raises(ValueError, match="circles_c"):
        shape_rendering.render_circles(camera, [[0, 0, 0.01, 0, 1, 0, 0.05]])


def test_convergence_domain_grid():
    from visualservo import photometric

    d = photometric.convergence_domain(
        [0.0, 0.02, 0.3], [0.0], translation_axis=0, max_iterations=150
    )
    assert d["status"].shape == (1, 3)
    # The desired pose itself and a 2 cm displacement converge (sub-pixel); 30 cm sideways the
    # camera no longer sees the texture it must match.
    assert d["converged"].tolist() == [[True, True, False]]
    assert d["iterations"][0, 0] == 0 and np.all(d["corner_error_px"][0, :2] < 0.05)
    assert d["status"][0, 2] in ("left_field_of_view", "max_time", "diverged")
    t = photometric.smooth_texture((50, 60), seed=3)
    assert t.shape == (50, 60) and t.min() == pytest.approx(0.1) and t.max() == pytest.approx(0.9)
    np.testing.assert_array_equal(t, photometric.smooth_texture((50, 60), seed=3))
