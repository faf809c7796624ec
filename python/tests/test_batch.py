"""Batch functions: (N, k) float64 in, new arrays out, the same numbers as
the single-entity calls row by row."""

import math

import numpy as np
import pytest

import horopter
import horopter.cga as cga

RNG = np.random.default_rng(7)


def close(a, b, tol=1e-12):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape
    assert not np.isnan(a).any() and not np.isnan(b).any()
    assert np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)), initial=0.0) <= tol


def test_transform_points_is_the_single_transform_row_by_row():
    m = cga.motor(cga.rotor([0.3, -1.0, 0.2], 2.9), [1e3, -3.0, 0.5])
    x = RNG.uniform(-1e3, 1e3, (1000, 3))
    y = m.apply_points(x)
    assert y.shape == (1000, 3) and y.dtype == np.float64
    close(y, np.array([m.transform(r) for r in x]))
    close(cga.transform_points(m, x), y, 0.0)
    close(y, x @ m.rotation_matrix().T + m.translation())
    h = m.matrix()
    close(y, (np.c_[x, np.ones(1000)] @ h.T)[:, :3])


def test_conformal_points_round_trip():
    x = RNG.uniform(-10, 10, (50, 3))
    c = cga.conformal_points(x)
    assert c.shape == (50, 5)
    close(c, np.array([cga.point(r).coeffs for r in x]), 0.0)
    close(cga.euclidean_points(c), x, 0.0)
    assert np.isnan(cga.euclidean_points(np.array([[1.0, 0, 0, 0, 1]]))).all()


def test_spheres_through_and_their_centres_and_radii():
    c = RNG.uniform(-5, 5, (200, 3))
    r = RNG.uniform(0.5, 3, 200)
    dirs = [RNG.normal(size=(200, 3)) for _ in range(4)]
    pts = [c + r[:, None] * d / np.linalg.norm(d, axis=1)[:, None] for d in dirs]
    pts[3][7] = pts[0][7] + (pts[1][7] - pts[0][7]) * 0.3 + (pts[2][7] - pts[0][7]) * 0.4  # coplanar row
    s = cga.spheres_through(*pts)
    assert s.shape == (200, 5)
    assert np.isnan(s[7]).all()
    for i in (0, 1, 50, 199):
        one = cga.sphere_through(*(cga.point(p[i]) for p in pts))
        close(s[i], one.coeffs, 0.0)
    assert cga.sphere_through(*(cga.point(p[7]) for p in pts)) is None
    centres, radii = cga.sphere_centres_radii(np.delete(s, 7, axis=0))
    close(centres, np.delete(c, 7, axis=0), 1e-9)
    close(radii, np.delete(r, 7), 1e-9)


def test_meet_spheres_and_circle_parts():
    c1 = RNG.uniform(-5, 5, (100, 3))
    c2 = c1 + RNG.uniform(-1, 1, (100, 3))
    c2[3] = c1[3]  # concentric: no circle
    s1 = np.array([cga.sphere(c, 1.0).coeffs for c in c1])
    s2 = np.array([cga.sphere(c, 1.2).coeffs for c in c2])
    k = cga.meet_spheres(s1, s2)
    assert k.shape == (100, 10) and np.isnan(k[3]).all()
    for i in (0, 10, 99):
        one = cga.meet(cga.Sphere(s1[i]), cga.Sphere(s2[i]))
        close(k[i], one.coeffs, 0.0)
    centres, normals, radii = cga.circle_centres_normals_radii(np.delete(k, 3, axis=0))
    for i, j in ((0, 0), (9, 10), (98, 99)):
        one = cga.meet(cga.Sphere(s1[j]), cga.Sphere(s2[j]))
        close(centres[i], one.centre(), 0.0)
        close(normals[i], one.normal(), 0.0)
        assert radii[i] == one.radius() or math.isnan(one.radius())


def test_dense_rows_of_every_kind():
    m = cga.motor(cga.rotor([1.0, 0.0, 0.0], 0.3), [1.0, 2.0, 3.0])
    for kind, coeffs in [(cga.Motor, m.coeffs), (cga.Sphere, cga.sphere([1.0, 2.0, 3.0], 0.5).coeffs),
                         (cga.Line, cga.line([0.0, 1.0, 0.0], [1.0, 1.0, 0.0]).coeffs)]:
        rows = np.tile(coeffs, (4, 1))
        d = cga.to_dense(rows, kind)
        assert d.shape == (4, 32)
        close(d[0], kind(coeffs).multivector().coeffs, 0.0)
        close(cga.from_dense(d, kind, 1e-14), rows, 1e-15)
    with pytest.raises(horopter.InvalidArgument, match="has a blade this type does not hold"):
        cga.from_dense(cga.to_dense(np.tile(m.coeffs, (2, 1)), cga.Motor), cga.Sphere)
    with pytest.raises(horopter.InvalidArgument, match="kind must be an entity or versor class"):
        cga.to_dense(np.zeros((1, 5)), int)
    with pytest.raises(ValueError, match="must have the same number of rows"):
        cga.dense_product(np.zeros((3, 32)), np.zeros((2, 32)))
    with pytest.raises(ValueError, match="op must be"):
        cga.dense_product(np.zeros((3, 32)), np.zeros((3, 32)), "wedge")
