"""No leak per call: the resident set after 1e5 calls of each kind minus the
resident set after 1e3 calls is at most 1 MB."""

import numpy as np

import horopter
import horopter.cga as cga


def rss_bytes():
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    import resource
    return pages * resource.getpagesize()


S1 = cga.sphere([0.0, 0.0, 0.0], 1.0)
S2 = cga.sphere([1.0, 0.2, 0.0], 1.2)
M = cga.motor(cga.rotor([0.0, 0.0, 1.0], 0.5), [0.0, 0.0, 1.0])
X = np.random.default_rng(0).uniform(-1, 1, (16, 3))
A = cga.Multivector(np.arange(32.0))


def calls():
    c = cga.meet(S1, S2)
    c.centre()
    M.apply(c)
    M.apply_points(X)
    cga.log(M, jacobian=True)
    cga.exp(np.zeros(6))
    (A * A) ^ A
    repr(c)
    try:
        cga.sphere([0.0, 0.0, 0.0], -1.0)
    except horopter.InvalidArgument:
        pass
    try:
        M.apply_points(X[:, :2])
    except ValueError:
        pass


def rss_growth(f, what):
    """RSS after 1e5 more iterations of f minus RSS after 1e3 warm-up iterations (bytes)."""
    for _ in range(1000):
        f()
    before = rss_bytes()
    for _ in range(100_000):
        f()
    grown = rss_bytes() - before
    print(f"RSS growth after 1e5 more iterations ({what}): {grown / 1024:.0f} KiB")
    return grown


def test_rss_growth_over_1e5_calls_is_below_1_mb():
    grown = rss_growth(calls, "10 calls each")
    assert grown <= 1 << 20, grown


def test_module_bindings_rss_growth_over_1e5_calls_is_below_1_mb():
    """The camera, foveation and recognition bindings: arrays in and out, an object, an error."""
    import pytest
    try:
        import horopter.camera as cam
        import horopter.foveation as fov
        import horopter.recognition as rec
    except ImportError:
        pytest.skip("camera, foveation or recognition not built")
    c = cam.PinholeCamera(640, 480, fx=500.0, fy=500.0, cx=320.0, cy=240.0, distortion=(-0.1, 0.01, 0, 0, 0))
    xf = fov.WideFromNarrow(np.eye(3), [0.02, 0.0, 0.0])
    ex = rec.GaborJetExtractor(rec.JetOptions(40, 30))
    window = np.random.default_rng(1).integers(0, 255, (30, 40)).astype(np.uint8)
    ahead = X + [0.0, 0.0, 3.0]

    def module_calls():
        c.project(ahead[0], jacobian=True)
        c.project_points(ahead)
        fov.wide_position(c, xf, 2.0)
        ex.jets(window)
        rec.jet_similarity(X[:, 0], X[:, 1])
        try:
            c.project([0.0, 0.0, -1.0])
        except ValueError:
            pass

    grown = rss_growth(module_calls, "module bindings")
    assert grown <= 1 << 20, grown
