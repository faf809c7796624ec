"""The array policy and the error types (docs/python.md, Arrays and Errors)."""

import numpy as np
import pytest

import horopter
import horopter.cga as cga

M = cga.motor(cga.rotor([0.2, -1.0, 0.4], 1.3), [1.0, -2.0, 3.0])


def test_error_hierarchy():
    assert issubclass(horopter.InvalidArgument, horopter.Error)
    assert issubclass(horopter.InvalidArgument, ValueError)
    assert issubclass(horopter.IoError, horopter.Error)
    assert issubclass(horopter.IoError, OSError)
    assert not issubclass(horopter.Error, ValueError)


def test_cxx_exception_becomes_invalid_argument_with_its_parts():
    with pytest.raises(horopter.InvalidArgument) as e:
        cga.sphere([0.0, 0.0, 0.0], -2.0)
    assert str(e.value).startswith("sphere: radius must be finite and >= 0")
    assert e.value.message.startswith("sphere: radius must be finite")
    assert e.value.value == "-2.000000"
    assert e.value.file == ""
    with pytest.raises(ValueError, match="rotor: axis: not a direction"):
        cga.rotor([0.0, 0.0, 0.0], 1.0)


@pytest.mark.parametrize(
    "bad, what",
    [
        (np.zeros((4, 2)), r"got shape \(4, 2\)"),
        (np.zeros(3), r"got shape \(3,\)"),
        (np.zeros((2, 3, 3)), r"got shape \(2, 3, 3\)"),
        (np.zeros((4, 3), dtype=complex), "got dtype complex128"),
        (np.array([[object(), 1, 2]], dtype=object), "got dtype object"),
        (np.zeros((4, 3), dtype=bool), "got dtype bool"),
        ([[1.0, 2.0], [3.0]], "not an array"),
        ("abc", "got dtype <U3"),
    ],
)
def test_bad_arrays_are_value_errors_naming_the_argument_and_shape(bad, what):
    with pytest.raises(ValueError, match=r"transform_points: argument 'points' must be a real array of shape \(N, 3\)"):
        M.apply_points(bad)
    with pytest.raises(horopter.InvalidArgument, match=what):
        cga.transform_points(M, bad)


def test_bad_vectors_name_the_argument():
    with pytest.raises(ValueError, match=r"sphere: argument 'centre' must be a real array of shape \(3,\) \(got shape \(2,\)\)"):
        cga.sphere([1.0, 2.0], 1.0)
    with pytest.raises(ValueError, match=r"exp: argument 'xi' must be a real array of shape \(6,\)"):
        cga.exp(np.zeros(5))
    with pytest.raises(ValueError, match=r"Motor.from_matrix: argument 'rotation' must be a real array of shape \(3, 3\)"):
        cga.Motor.from_matrix(np.eye(4), [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="got dtype complex128"):
        cga.point(np.array([1j, 0, 0]))


def test_other_dtypes_and_non_contiguous_arrays_are_converted():
    rng = np.random.default_rng(3)
    x = rng.uniform(-5, 5, (40, 3))
    want = M.apply_points(x)
    assert want.dtype == np.float64 and want.flags.c_contiguous and want.shape == (40, 3)
    np.testing.assert_array_equal(M.apply_points(x.astype(np.float32)), M.apply_points(x.astype(np.float32).astype(np.float64)))
    big = np.zeros((40, 6))
    big[:, ::2] = x  # a strided view
    assert not big[:, ::2].flags.c_contiguous
    np.testing.assert_array_equal(M.apply_points(big[:, ::2]), want)
    np.testing.assert_array_equal(M.apply_points(np.asfortranarray(x)), want)
    np.testing.assert_array_equal(M.apply_points(x.tolist()), want)
    xi = np.round(x).astype(np.int32)
    np.testing.assert_array_equal(M.apply_points(xi), M.apply_points(xi.astype(np.float64)))
    np.testing.assert_array_equal(cga.point(np.float32([1, 2, 3])).coeffs, cga.point([1.0, 2.0, 3.0]).coeffs)
    assert M.apply_points(np.zeros((0, 3))).shape == (0, 3)


def test_outputs_are_new_arrays():
    x = np.ones((5, 3))
    y = M.apply_points(x)
    y[:] = 0
    assert (x == 1).all()
    s = cga.sphere([1.0, 2.0, 3.0], 1.0)
    c = s.coeffs
    c[0] = 99
    assert s.coeffs[0] == 1.0


def test_entity_constructor_checks_blades_and_size():
    with pytest.raises(horopter.InvalidArgument, match="'e12' is not a blade of this type"):
        cga.Sphere({"e12": 1.0})
    with pytest.raises(ValueError, match=r"Sphere: argument 'coeffs' must be a real array of shape \(5,\)"):
        cga.Sphere([1.0, 2.0])
    with pytest.raises(horopter.InvalidArgument, match="not a blade name"):
        cga.Multivector({"e9": 1.0})
    with pytest.raises(horopter.InvalidArgument, match="has a blade this type does not hold"):
        cga.Sphere.from_multivector(cga.Multivector({"e12": 1.0}))


def test_round_extractors_of_flat_elements_raise():
    flat = cga.Sphere.from_plane(cga.plane([0.0, 0.0, 1.0], 2.0))
    assert flat.is_plane()
    with pytest.raises(horopter.InvalidArgument, match="Sphere.centre: a flat sphere"):
        flat.centre()
    with pytest.raises(horopter.InvalidArgument, match="Point.euclidean: a point at infinity"):
        cga.Point({"einf": 1.0}).euclidean()
