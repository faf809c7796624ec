"""Every horopter.cga binding, and the geometric ones of horopter.binocular
and horopter.stereo, against the C++ library on the same inputs:
python/tests/cxx_reference*.cpp compute each case through the C++ API and
print inputs and results; here the same call goes through Python."""

import math

import numpy as np
import pytest

import horopter
import horopter.cga as cga

MODULES = {"cga": cga}
for _m in ("binocular", "stereo"):
    if hasattr(horopter._horopter, _m):
        MODULES[_m] = __import__(f"horopter.{_m}", fromlist=["_"])


def decode(v):
    """JSON -> Python argument: entities as their classes, lists as arrays."""
    if isinstance(v, dict):
        t = v["type"]
        if t == "StereoRig":
            return MODULES["binocular"].StereoRig.from_angles(*v["args"])
        if t in ("BinocularFrame", "HoropterPencil"):
            return getattr(MODULES["binocular"], t)(decode(v["rig"]))
        return getattr(cga, t)(v["coeffs"])
    if isinstance(v, list):
        return np.array(v, dtype=np.float64)
    return v


def concat(f, items):
    """The (kinds, values) of f over items, concatenated."""
    kinds, vals = [], []
    for e in items:
        k, v = f(e)
        kinds += k
        vals += v
    return kinds, vals


def flatten(x):
    """A result (entity, array, tuple, None, number) as a flat list of floats, with its structure."""
    if x is None:
        return ["None"], []
    if isinstance(x, (tuple, list)) and not isinstance(x, np.ndarray):
        return concat(flatten, x)
    if hasattr(x, "coeffs"):
        return [type(x).__name__], list(x.coeffs)
    a = np.asarray(x, dtype=np.float64)
    return [f"array{a.shape}"], list(a.ravel())


def flatten_expected(v):
    if v is None:
        return ["None"], []
    if isinstance(v, dict):
        return [v["type"]], v["coeffs"]
    if isinstance(v, list) and v and (isinstance(v[0], dict) or v[0] is None):
        return concat(flatten_expected, v)
    if isinstance(v, list) and v and isinstance(v[0], list) and v[0] and isinstance(v[0][0], (dict,)):
        raise AssertionError("unexpected nesting")
    a = np.asarray(v, dtype=np.float64)
    return [f"array{a.shape}"], list(a.ravel())


def call(op, args):
    mod = cga
    if ":" in op:  # "binocular:f", "stereo:f"
        name, op = op.split(":")
        mod = MODULES[name]
    if "." in op:
        cls, meth = op.split(".")
        return getattr(getattr(mod, cls), meth)(*args)  # a method (first argument self) or a static method
    return getattr(mod, op)(*args)


def compare(case, got):
    kinds, vals = flatten(got)
    # tuples of (array, matrix...) results are lists of lists in JSON
    res = case["result"]
    if isinstance(got, tuple) and not (len(got) == 2 and all(hasattr(g, "coeffs") for g in got)):
        assert len(got) == len(res)
        ekinds, evals = concat(flatten_expected, res)
    else:
        ekinds, evals = flatten_expected(res)
    assert kinds == ekinds, (case["op"], kinds, ekinds)
    assert len(vals) == len(evals)
    for a, b in zip(vals, evals):
        assert not math.isnan(a) and not math.isnan(b), case["op"]
        assert abs(a - b) <= 1e-12 * max(1.0, abs(b)), (case["op"], a, b)


def test_the_reference_covers_every_bound_function(cxx_cases):
    ops = {c["op"].split(".")[0] for c in cxx_cases}
    # every module-level function of horopter.cga that takes entities or vectors
    for name in ["point", "sphere", "sphere_r2", "sphere_through", "plane", "plane_through", "line_through", "line",
                 "circle_through", "point_pair", "flat_point", "meet", "invert", "reflect", "project", "rotor",
                 "rotor_between", "exp_rotor", "log", "exp", "motor", "translator", "compose", "inverse",
                 "left_jacobian", "right_jacobian", "left_jacobian_inverse", "right_jacobian_inverse", "adjoint",
                 "rplus", "rminus", "transform", "interpolate", "orthogonalize", "apply", "transform_points"]:
        assert name in ops, name
    assert len(cxx_cases) > 600
    if "binocular" in MODULES:
        for name in ["binocular:BinocularFrame", "binocular:binocular_from_head", "binocular:head_from_binocular",
                     "binocular:log_polar_image_head", "binocular:StereoRig", "binocular:HoropterPencil",
                     "binocular:inversion_sphere", "stereo:triangulate_dlt", "stereo:triangulate_disparity"]:
            assert name in ops, name


def test_every_case_agrees_with_cxx(cxx_cases):
    checked = 0
    for case in cxx_cases:
        args = [decode(a) for a in case["args"]]
        got = call(case["op"], args)
        compare(case, got)
        checked += 1
    assert checked == len(cxx_cases)


def test_points_come_back_as_tuples_of_points(cxx_cases):
    pp = [c for c in cxx_cases if c["op"] == "PointPair.points"]
    assert pp
    for c in pp:
        got = call(c["op"], [decode(a) for a in c["args"]])
        assert isinstance(got, tuple) and all(isinstance(p, cga.Point) for p in got)
