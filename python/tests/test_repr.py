"""Printing with blade names, __repr__ that round-trips, pickling."""

import math
import pickle

import numpy as np

import horopter.cga as cga

NS = vars(cga)


def elements():
    a, b, c, d = (cga.point(x) for x in ([0.1, 0.2, 0.3], [1.0, -0.5, 2.0], [-1.0, 0.7, 0.2], [0.3, 0.3, -1.1]))
    s = cga.sphere_through(a, b, c, d)
    p = cga.plane_through(a, b, c)
    m = cga.motor(cga.rotor([1.0, 2.0, 3.0], 0.7), [0.1, 1e-17, -3.0])
    return [a, s, p, cga.line_through(a, b), cga.circle_through(a, b, c), cga.point_pair(a, b),
            cga.flat_point([1.0, 2.0, 3.0]), cga.rotor([0.0, 1.0, 0.0], -2.0), cga.translator([1.0, 2.0, 3.0]), m,
            cga.Multivector(np.random.default_rng(1).normal(size=32)), cga.Multivector({"e1+": -0.0, "1": 2.5})]


def test_repr_round_trips_bit_for_bit():
    for x in elements():
        y = eval(repr(x), NS)
        assert type(y) is type(x)
        assert y == x, repr(x)
        assert np.array_equal(np.signbit(y.coeffs), np.signbit(x.coeffs))
    nan = cga.Point({"e1": math.nan, "e0": 1.0})
    back = eval(repr(nan), NS)
    assert math.isnan(back.coeffs[0])


def test_str_uses_blade_names():
    assert str(cga.point([1.0, 0.0, 0.0])) == "1*e1 + 1*e0 + 0.5*einf"
    assert str(cga.Multivector({"e1+": 2.0, "1": -1.0})) == "-1 + 2*e1+"
    assert cga.Multivector({"e1+": 2.0}).to_string(null_basis=True) == "-2*e10 + 1*e1inf"
    assert repr(cga.sphere([0.0, 0.0, 0.0], 1.0)) == "Sphere({'e1': 0.0, 'e2': 0.0, 'e3': 0.0, 'e0': 1.0, 'einf': -0.5})"
    assert cga.Sphere.blades == ("e1", "e2", "e3", "e0", "einf")
    assert cga.Motor.blades == ("1", "e12", "e13", "e23", "e1inf", "e2inf", "e3inf", "e123inf")


def test_pickle_and_copy():
    import copy
    for x in elements():
        assert pickle.loads(pickle.dumps(x)) == x
        assert copy.deepcopy(x) == x


def test_entities_and_dense_multivector_convert_both_ways():
    for x in elements()[:10]:
        mv = x.multivector()
        assert isinstance(mv, cga.Multivector)
        back = type(x).from_multivector(mv, 1e-14)
        # exact up to the rounding of one addition per coefficient (docs/conventions.md)
        assert np.max(np.abs(back.coeffs - x.coeffs) / np.maximum(1.0, np.abs(x.coeffs))) <= 4e-16
