"""horopter.camera and horopter.foveation against independent truth: the
projection against OpenCV's distortion formula written out in NumPy and
central differences, the wide/narrow pixel (Eqs. 7-8) against the projection
of R (Z e3 - t), ellipses of drawn masks, the window map, the colour tracker
on a moving disc, and the error paths."""

import math

import numpy as np
import pytest

import horopter.camera as cam
import horopter.cga as cga
import horopter.foveation as fov


def rodrigues(axis, angle):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def opencv_pixel(X, fx, fy, cx, cy, skew, d):
    """OpenCV's model (calib3d docs), with the skew term u = fx x_d + skew y_d + cx."""
    k1, k2, p1, p2, k3 = d
    x, y = X[0] / X[2], X[1] / X[2]
    r2 = x * x + y * y
    radial = 1 + k1 * r2 + k2 * r2 ** 2 + k3 * r2 ** 3
    xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    return np.array([fx * xd + skew * yd + cx, fy * yd + cy])


D = (-0.21, 0.05, 1e-3, -5e-4, -0.004)
CAMERA = dict(fx=520.0, fy=515.0, cx=321.5, cy=238.0, skew=0.7, distortion=D)


@pytest.mark.parametrize("X", [(0.1, -0.2, 1.5), (-0.4, 0.3, 2.0), (1e-3, 0.0, 1e3), (350.0, -210.0, 900.0)])
def test_projection_formula_and_jacobian(X):
    c = cam.PinholeCamera(640, 480, **CAMERA)
    uv, J = c.project(X, jacobian=True)
    truth = opencv_pixel(np.array(X), CAMERA["fx"], CAMERA["fy"], CAMERA["cx"], CAMERA["cy"], CAMERA["skew"], D)
    np.testing.assert_allclose(uv, truth, rtol=0, atol=1e-9)
    h = 1e-6 * max(1.0, np.linalg.norm(X))
    num = np.column_stack([(opencv_pixel(np.array(X) + h * e, 520.0, 515.0, 321.5, 238.0, 0.7, D) -
                            opencv_pixel(np.array(X) - h * e, 520.0, 515.0, 321.5, 238.0, 0.7, D)) / (2 * h)
                           for e in np.eye(3)])
    assert np.all(np.isfinite(J))
    np.testing.assert_allclose(J, num, rtol=1e-6, atol=1e-6 * np.abs(num).max())
    back = c.backproject(uv, X[2])
    np.testing.assert_allclose(back, X, rtol=1e-9, atol=1e-9)


def test_projection_batch_repr_and_errors():
    c = cam.PinholeCamera(640, 480, **CAMERA)
    pts = np.array([[0.1, 0.2, 1.0], [0.0, 0.0, -1.0], [-0.3, 0.1, 2.0]])
    uv = c.project_points(pts)
    np.testing.assert_allclose(uv[0], c.project(pts[0]), rtol=0, atol=1e-12)
    assert np.all(np.isnan(uv[1]))
    np.testing.assert_allclose(uv[2], c.project(pts[2]), rtol=0, atol=1e-12)
    again = eval(repr(c), {"PinholeCamera": cam.PinholeCamera})
    assert again == c
    np.testing.assert_allclose(c.K, [[520.0, 0.7, 321.5], [0, 515.0, 238.0], [0, 0, 1]], rtol=0, atol=0)
    assert c.in_image([0, 0]) and not c.in_image([639.5, 10])
    with pytest.raises(ValueError):
        cam.PinholeCamera(640, 480, fx=0.0, fy=500.0, cx=320.0, cy=240.0)
    with pytest.raises(ValueError):
        cam.PinholeCamera(640, 480, fx=float("nan"), fy=500.0, cx=320.0, cy=240.0)
    with pytest.raises(ValueError, match="z > 0"):
        c.project([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="'X'"):
        c.project_points(np.zeros((4, 2)))


def make_xf():
    R = rodrigues([0.3, -1.0, 0.2], 0.05)  # narrow -> wide
    t = np.array([0.02, -0.03, 0.01])      # the wide centre in narrow coordinates
    return fov.WideFromNarrow(R, t), R, t


@pytest.mark.parametrize("Z", [0.3, 1.0, 4.0, 1e3])
def test_wide_position_is_the_projection_of_the_narrow_axis_point(Z):
    xf, R, t = make_xf()
    wide = cam.PinholeCamera(640, 480, **CAMERA)
    Mw = R @ (np.array([0.0, 0.0, Z]) - t)
    np.testing.assert_allclose(xf.wide_from_narrow([0, 0, Z]), Mw, rtol=0, atol=1e-12 * Z)
    np.testing.assert_allclose(xf.narrow_from_wide(Mw), [0, 0, Z], rtol=0, atol=1e-12 * Z)
    ideal = np.array([CAMERA["fx"] * Mw[0] / Mw[2] + CAMERA["skew"] * Mw[1] / Mw[2] + CAMERA["cx"],
                      CAMERA["fy"] * Mw[1] / Mw[2] + CAMERA["cy"]])
    np.testing.assert_allclose(fov.ideal_wide_position(wide, xf, Z), ideal, rtol=0, atol=1e-9)
    np.testing.assert_allclose(fov.wide_position(wide, xf, Z), wide.project(Mw), rtol=0, atol=1e-8)
    assert xf.narrow_depth(Mw) == pytest.approx(Z, rel=1e-12)


def test_wide_from_narrow_motor_round_trip_and_errors():
    xf, R, t = make_xf()
    M = xf.wide_T_narrow()
    assert isinstance(M, cga.Motor)
    back = fov.WideFromNarrow.from_motor(M)
    np.testing.assert_allclose(back.R, R, rtol=0, atol=1e-14)
    np.testing.assert_allclose(back.t, t, rtol=0, atol=1e-14)
    wide = cam.PinholeCamera(640, 480, **CAMERA)
    with pytest.raises(ValueError):
        fov.ideal_wide_position(wide, xf, 0.0)
    with pytest.raises(ValueError):
        fov.ideal_wide_position(wide, xf, float("nan"))
    behind = fov.WideFromNarrow(np.eye(3), [0.0, 0.0, 5.0])  # the wide camera 5 m ahead on the axis
    with pytest.raises(ValueError, match="behind"):
        fov.ideal_wide_position(wide, behind, 1.0)
    with pytest.raises(ValueError):
        fov.WideFromNarrow(np.diag([1.0, 1.0, -1.0]), [0, 0, 0])  # a reflection


@pytest.mark.parametrize("sign", [1, -1])
def test_angular_error_signs(sign):
    c = cam.PinholeCamera(640, 480, fx=500.0, fy=500.0, cx=320.0, cy=240.0)
    th = sign * 0.1
    yaw, pitch = fov.angular_error(c, [320 + 500 * math.tan(th), 240.0], [320.0, 240.0])
    assert yaw == pytest.approx(th, abs=1e-12) and pitch == pytest.approx(0.0, abs=1e-12)
    yaw, pitch = fov.angular_error(c, [320.0, 240 - 500 * math.tan(th)], [320.0, 240.0])  # above: image -v
    assert pitch == pytest.approx(th, abs=1e-12) and yaw == pytest.approx(0.0, abs=1e-12)


def ellipse_mask(h, w, c, a, b, angle):
    yy, xx = np.mgrid[0:h, 0:w]
    dx, dy = xx - c[0], yy - c[1]
    u = dx * math.cos(angle) + dy * math.sin(angle)
    v = -dx * math.sin(angle) + dy * math.cos(angle)
    return ((u / a) ** 2 + (v / b) ** 2 <= 1).astype(np.uint8) * 255


def test_ellipse_from_mask_and_window():
    m = ellipse_mask(240, 320, (150.3, 110.7), 60.0, 25.0, 0.4)
    e = fov.Ellipse.from_mask(m)
    np.testing.assert_allclose(e.centre, (150.3, 110.7), atol=0.05)
    assert e.a == pytest.approx(60.0, abs=0.3) and e.b == pytest.approx(25.0, abs=0.3)
    assert e.angle % math.pi == pytest.approx(0.4, abs=0.01)
    assert eval(repr(e), {"Ellipse": fov.Ellipse}).a == e.a
    img = np.dstack([m // 2, m, np.zeros_like(m)])
    w = fov.warp_window(img, fov.Ellipse((150.3, 110.7), 60.0, 25.0, 0.4), 80, 60)
    assert w["image"].shape == (60, 80, 3) and w["mask"].shape == (60, 80)
    A = w["window_from_image"]
    # the ellipse's centre goes to the window's centre, its end of axis u to the right edge
    np.testing.assert_allclose(A[:, :2] @ [150.3, 110.7] + A[:, 2], [39.5, 29.5], atol=1e-9)
    end = np.array([150.3 + 60 * math.cos(0.4), 110.7 + 60 * math.sin(0.4)])
    np.testing.assert_allclose(A[:, :2] @ end + A[:, 2], [79.5, 29.5], atol=1e-9)
    inside = w["mask"] > 0
    assert inside.mean() == pytest.approx(math.pi / 4, abs=0.03)
    # the object's ellipse fills the window's (its rim blends with the outside: bilinear sampling)
    yy, xx = np.mgrid[0:60, 0:80]
    core = ((xx - 39.5) / 40) ** 2 + ((yy - 29.5) / 30) ** 2 <= 0.8
    assert np.all(w["image"][core][:, 1] == 255) and np.all(w["image"][~inside] == 0)
    with pytest.raises(ValueError):
        fov.Ellipse((0, 0), 0.1, 5.0)
    with pytest.raises(ValueError):
        fov.Ellipse.from_mask(np.zeros((20, 20), np.uint8))


def test_colour_tracker_follows_a_moving_disc():
    def frame(cx):
        img = np.full((240, 320, 3), 90, np.uint8)
        d = ellipse_mask(240, 320, (cx, 120.0), 20.0, 20.0, 0.0) > 0
        img[d] = (30, 40, 220)  # a red disc (BGR) on grey
        return img
    t = fov.ColourTracker(frame(100.0), fov.Ellipse((100.0, 120.0), 20.0, 20.0))
    for k in range(1, 8):
        r = t.track(frame(100.0 + 6 * k))
        assert r["found"]
        np.testing.assert_allclose(r["ellipse"].centre, (100.0 + 6 * k, 120.0), atol=1.0)
    assert not t.lost
    with pytest.raises(ValueError):
        t.track(np.zeros((240, 320), np.uint8))  # grey: the tracker needs BGR
