"""horopter.binocular: the rig, (σ, τ, κ) coordinates against their analytic
definitions, Jacobians against central differences, the batch form against
the single calls, the 3D log-polar image against an inversion through
horopter.cga."""

import math

import numpy as np
import pytest

import horopter

pytest.importorskip("horopter.binocular", reason="the library was built without the binocular module")
import horopter.binocular as bino
import horopter.cga as cga

RIG = bino.StereoRig.from_angles(0.12, 0.2, version=0.05, tilt=0.1)
FRAME = bino.BinocularFrame(RIG)
RNG = np.random.default_rng(11)


def front_points(n):
    h = np.c_[RNG.uniform(-1, 1, n), RNG.uniform(-1, 1, n), RNG.uniform(0.3, 3, n)]
    return np.array([RIG.base_from_head(p) for p in h])


def test_rig_geometry():
    assert RIG.baseline == pytest.approx(0.12, abs=1e-15)
    np.testing.assert_allclose(np.linalg.norm(RIG.right_centre() - RIG.left_centre()), 0.12, atol=1e-15)
    np.testing.assert_allclose(RIG.vergence, 0.2, atol=1e-14)
    np.testing.assert_allclose(RIG.version, 0.05, atol=1e-14)
    f = RIG.fixation_point()
    assert f is not None
    # on both optical axes
    for c, a in ((RIG.left_centre(), RIG.left_axis()), (RIG.right_centre(), RIG.right_axis())):
        assert np.linalg.norm(np.cross(f - c, a)) < 1e-12
    assert isinstance(RIG.base_T_head(), cga.Motor)
    with pytest.raises(horopter.InvalidArgument, match="baseline must be > 0"):
        bino.StereoRig.from_angles(-1.0, 0.1)


def test_coordinates_are_the_analytic_ones():
    lc, rc = RIG.left_centre(), RIG.right_centre()
    for p in front_points(50):
        s, t, k = FRAME.to_binocular(p)
        u, v = lc - p, rc - p
        assert s == pytest.approx(math.acos(u @ v / np.linalg.norm(u) / np.linalg.norm(v)), abs=1e-9)
        assert t == pytest.approx(math.log(np.linalg.norm(v) / np.linalg.norm(u)), abs=1e-12)
        h = RIG.head_from_base(p)
        assert k == pytest.approx(math.atan2(-h[1], h[2]), abs=1e-12)
        np.testing.assert_allclose(FRAME.from_binocular([s, t, k]), p, atol=1e-12)
        np.testing.assert_allclose(bino.binocular_from_head(h, RIG.half_baseline), [s, t, k], atol=1e-12)


def test_jacobians_against_central_differences():
    for p in front_points(5):
        b, J = FRAME.to_binocular(p, jacobian=True)
        num = np.zeros((3, 3))
        for j in range(3):
            e = np.zeros(3)
            e[j] = 1e-6
            num[:, j] = (FRAME.to_binocular(p + e) - FRAME.to_binocular(p - e)) / 2e-6
        np.testing.assert_allclose(J, num, atol=1e-6 * np.abs(num).max())
        q, Jp = FRAME.from_binocular(b, jacobian=True)
        np.testing.assert_allclose(Jp @ J, np.eye(3), atol=1e-9)


def test_batch_matches_single_and_reports_status():
    p = front_points(100)
    p[5] = RIG.base_from_head([0.0, 0.0, -1.0])  # behind
    p[6] = [np.nan, 0.0, 0.0]
    p[7] = RIG.left_centre() * 3  # on the baseline axis
    b, status = FRAME.to_binocular_points(p)
    assert b.shape == (100, 3) and status.dtype == np.uint8
    assert list(status[5:8]) == [3, 1, 2]
    assert np.isnan(b[5:8]).all()
    ok = status == 0
    assert ok.sum() == 97
    for i in np.flatnonzero(ok)[:10]:
        np.testing.assert_array_equal(b[i], FRAME.to_binocular(p[i]))
    with pytest.raises(horopter.InvalidArgument, match="not in front of the rig"):
        FRAME.to_binocular(p[5])


def test_log_polar_image_is_the_inversion_about_lc():
    k = 0.3
    s = bino.inversion_sphere(RIG, k)
    rc2 = bino.inverted_right_centre(RIG, k)
    for p in front_points(20):
        b = FRAME.to_binocular(p)
        img_head = bino.log_polar_image_head(b, RIG.half_baseline, k)
        inv = cga.invert(s, cga.point(p))
        np.testing.assert_allclose(RIG.base_from_head(img_head), inv.euclidean(), atol=1e-10)
        # |P' − RC'| = (k²/B) e^τ
        assert np.linalg.norm(inv.euclidean() - rc2) == pytest.approx(k * k / RIG.baseline * math.exp(b[1]), rel=1e-10)


def test_horopter_pencil_spheres_pass_through_both_centres():
    h = bino.HoropterPencil(RIG)
    for d in (-0.5, 0.0, 0.3, 2.0):
        s = h.sphere(d)
        assert s.radius() == pytest.approx(h.radius(d), rel=1e-12)
        for c in (RIG.left_centre(), RIG.right_centre()):
            assert abs(s.signed_power(cga.point(c))) < 1e-12
    p = front_points(1)[0]
    d = h.parameter_through(p)
    assert abs(h.sphere(d).signed_power(cga.point(p))) < 1e-10
    vm = h.vieth_mueller_circle()
    assert isinstance(vm, cga.Circle)
