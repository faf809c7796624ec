"""horopter.stereo: calibration read/write, ZNCC matching of two NumPy images
with a known shift, triangulation with covariance against first-order
propagation computed here."""

import os

import numpy as np
import pytest

import horopter

pytest.importorskip("horopter.stereo", reason="the library was built without the stereo module")
import horopter.stereo as st

F_PX, B, CX, CY = 500.0, 0.1, 160.0, 120.0


def calib():
    c = st.StereoCalibration()
    c.M1 = c.M2 = np.array([[F_PX, 0, CX], [0, F_PX, CY], [0, 0, 1.0]])
    c.D1 = c.D2 = np.zeros((1, 5))
    c.R = np.eye(3)
    c.T = np.array([[-B], [0.0], [0.0]])
    tx = np.array([[0, 0, 0], [0, 0, B], [0, -B, 0.0]])
    c.E = tx
    Kinv = np.linalg.inv(c.M1)
    c.F = Kinv.T @ tx @ Kinv
    c.image_size = (320, 240)
    return c


def test_calibration_write_read_round_trip(tmp_path):
    c = calib()
    c.validate()
    for ext in ("yml", "xml"):
        path = tmp_path / f"calib.{ext}"
        st.write_calibration(path, c)
        back, notes = st.read_calibration(str(path))
        assert notes == []
        for name in ("M1", "D1", "M2", "D2", "R", "T", "E", "F"):
            np.testing.assert_array_equal(getattr(back, name), getattr(c, name))
        assert back.image_size == (320, 240)
        assert back.Q is None and not back.has_rectification()


def test_calibration_errors(tmp_path):
    with pytest.raises(horopter.IoError) as e:
        st.read_calibration(tmp_path / "missing.yml")
    assert isinstance(e.value, OSError) and "missing.yml" in str(e.value)
    bad = tmp_path / "bad.yml"
    bad.write_text("%YAML:1.0\n---\nM1: 3\n")
    with pytest.raises(horopter.IoError):
        st.read_calibration(bad)
    c = calib()
    c.M1 = np.eye(2)
    with pytest.raises(horopter.InvalidArgument, match="M1"):
        st.write_calibration(tmp_path / "x.yml", c)
    assert not (tmp_path / "x.yml").exists()


def shifted_pair(d, h=120, w=200, seed=5):
    rng = np.random.default_rng(seed)
    tex = rng.uniform(0, 255, (h, w + d + 20))
    # smooth a little so that sub-pixel refinement has gradients to work with
    k = np.array([1, 4, 6, 4, 1.0]) / 16
    tex = np.apply_along_axis(lambda r: np.convolve(r, k, "same"), 1, tex)
    tex = np.apply_along_axis(lambda c: np.convolve(c, k, "same"), 0, tex)
    left = tex[:, 10:10 + w].astype(np.uint8)
    right = tex[:, 10 + d:10 + d + w].astype(np.uint8)  # right[x − d] = left[x]: x_right = x_left − d
    return left, right


def test_zncc_finds_a_known_shift():
    d = 7
    left, right = shifted_pair(d)
    pts = np.array([[x, y] for y in range(20, 100, 10) for x in range(40, 180, 10)], dtype=np.float64)
    params = st.ZnccParams(d_min=0, d_max=20)
    matches, stats = st.match_rectified(left, right, pts, params)
    assert stats["matched"] == len(matches["index"]) >= 0.9 * len(pts)
    np.testing.assert_allclose(matches["disparity"], d, atol=0.05)
    np.testing.assert_allclose(matches["right"][:, 0], matches["left"][:, 0] - matches["disparity"], atol=1e-4)
    assert (matches["score"] > 0.9).all()
    # the same from float32 images and from non-contiguous views
    m32, _ = st.match_rectified(left.astype(np.float32), right.astype(np.float32), pts, params)
    np.testing.assert_allclose(m32["disparity"], matches["disparity"], atol=1e-4)
    big = np.zeros((left.shape[0], left.shape[1] * 2), np.uint8)
    big[:, ::2] = left
    mv, _ = st.match_rectified(big[:, ::2], right, pts, params)
    np.testing.assert_array_equal(mv["disparity"], matches["disparity"])
    # unrectified path with the fundamental matrix of the rectified rig
    me, _ = st.match_epipolar(left, right, pts, calib().F, st.ZnccParams.epipolar())
    assert len(me["index"]) >= 0.8 * len(pts)
    np.testing.assert_allclose(me["disparity"], d, atol=0.3)


def test_zncc_bad_input():
    left, right = shifted_pair(3)
    pts = np.array([[50.0, 50.0]])
    with pytest.raises(ValueError, match=r"match_rectified: argument 'left' must be a grey image.*got shape \(10, 10, 3\) of dtype uint8"):
        st.match_rectified(np.zeros((10, 10, 3), np.uint8), right, pts)
    with pytest.raises(ValueError, match="got dtype complex128"):
        st.match_rectified(left.astype(complex), right, pts)
    with pytest.raises(ValueError, match=r"argument 'points' must be a real array of shape \(N, 2\)"):
        st.match_rectified(left, right, np.zeros((3, 3)))
    with pytest.raises(horopter.InvalidArgument, match="half_window"):
        st.match_rectified(left, right, pts, st.ZnccParams(half_window=40))
    with pytest.raises(horopter.InvalidArgument, match="not a field"):
        st.ZnccParams(half_windw=4)
    p = st.ZnccParams.middlebury(0, 31)
    assert p.half_window == 4 and p.shiftable_windows == 2
    assert "half_window=4" in repr(p)


def test_triangulation_with_covariance():
    K = np.array([[F_PX, 0, CX], [0, F_PX, CY], [0, 0, 1.0]])
    P1 = K @ np.c_[np.eye(3), np.zeros(3)]
    P2 = K @ np.c_[np.eye(3), [-B, 0, 0]]
    X = np.array([0.2, -0.1, 2.0])

    def project(P, X):
        x = P @ np.r_[X, 1]
        return x[:2] / x[2]

    x1, x2 = project(P1, X), project(P2, X)
    Xt, cov, J = st.triangulate_dlt(P1, P2, x1, x2, 0.5)
    np.testing.assert_allclose(Xt, X, atol=1e-12)
    num = np.zeros((3, 4))
    for j in range(4):
        e = np.zeros(4)
        e[j] = 1e-5
        a = st.triangulate_dlt(P1, P2, x1 + e[:2], x2 + e[2:], 0.5)[0]
        b = st.triangulate_dlt(P1, P2, x1 - e[:2], x2 - e[2:], 0.5)[0]
        num[:, j] = (a - b) / 2e-5
    np.testing.assert_allclose(J, num, atol=1e-6)
    np.testing.assert_allclose(cov, 0.25 * J @ J.T, rtol=1e-12)
    # disparity form with Q of the same rig (cv::stereoRectify's layout)
    Q = np.array([[1, 0, 0, -CX], [0, 1, 0, -CY], [0, 0, 0, F_PX], [0, 0, 1 / B, 0]])
    d = x1[0] - x2[0]
    Xd, covd = st.triangulate_disparity(Q, np.array([[x1[0], x1[1], d], [x1[0], x1[1], 0.0]]), 0.5)
    np.testing.assert_allclose(Xd[0], X, atol=1e-12)
    assert np.isnan(Xd[1]).all() and np.isnan(covd[1]).all()
    # Z = f B / d: var(Z) = (Z/d)² var(d), var(d) = 2 σ²
    Z = X[2]
    assert covd[0][2, 2] == pytest.approx((Z / d) ** 2 * 2 * 0.25, rel=1e-9)
