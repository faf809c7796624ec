"""horopter.recognition against independent truth: the jets against a NumPy
direct convolution of the kernel formula, the similarity and kernel against
their formulas (Eqs. 9 and 11), the recognizer on two classes it must tell
apart, model files round trip, cascades, and the error paths."""

import math
import os
import tempfile

import numpy as np
import pytest

import horopter
import horopter.recognition as rec


def texture(w, h, seed):
    """Smoothed uniform noise with an oblique edge (what the C++ tests use)."""
    rng = np.random.default_rng(seed)
    img = rng.uniform(0, 255, size=(h, w))
    k = np.array([1, 4, 6, 4, 1], float) / 16
    for axis in (0, 1):
        img = np.apply_along_axis(lambda r: np.convolve(r, k, mode="same"), axis, img)
    yy, xx = np.mgrid[0:h, 0:w]
    img += 60 * (xx + 0.5 * yy > 0.6 * w)
    return np.clip(img, 0, 255).astype(np.uint8)


def psi(k, phi, sigma, dx, dy):
    """The kernel of the module's docs: k^2/s^2 exp(-k^2|x|^2/(2 s^2)) (exp(i k.x) - exp(-s^2/2))."""
    kx, ky = k * math.cos(phi), k * math.sin(phi)
    env = k * k / (sigma * sigma) * np.exp(-k * k * (dx * dx + dy * dy) / (2 * sigma * sigma))
    return env * (np.exp(1j * (kx * dx + ky * dy)) - math.exp(-sigma * sigma / 2))


def grating(w, h, angle, period, seed):
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:h, 0:w]
    u = xx * math.cos(angle) + yy * math.sin(angle)
    img = 128 + 80 * np.sin(2 * math.pi * u / period + rng.uniform(0, 2 * math.pi)) + rng.normal(0, 12, (h, w))
    return np.clip(img, 0, 255).astype(np.uint8)


def test_layout_at_80x60():
    o = rec.JetOptions(80, 60)
    assert (o.width, o.height, o.grid_step) == (80, 60, 6)
    lay = rec.jet_layout(o)
    k = lay.kernels
    # at half the reference width the wave numbers double: nu = 0 reaches pi and is dropped
    assert k.shape == (32, 4)
    assert set(k[:, 0].astype(int)) == {1, 2, 3, 4}
    np.testing.assert_allclose(k[0, 2], 2 ** (-1.5) * math.pi * 2, rtol=1e-15)
    p = lay.points
    assert lay.dimension == p.shape[0] * 32
    cx, cy = (80 - 1) / 2, (60 - 1) / 2
    assert np.all(((p[:, 0] - cx) / 40) ** 2 + ((p[:, 1] - cy) / 30) ** 2 <= 1)
    assert np.all((p - 3) % 6 == 0)
    assert o.frequency_set == "wiskott" and o.high_frequency == "drop"
    o.frequency_set = "paper_literal"  # no pi: every scaled wave number below pi, none dropped
    lit = rec.jet_layout(o).kernels
    assert lit.shape == (40, 4)
    np.testing.assert_allclose(lit[8:, 2], k[:, 2] / math.pi, rtol=1e-15)
    o.frequency_set, o.high_frequency = "wiskott", "clamp"
    assert rec.jet_layout(o).kernels.shape == (40, 4)
    with pytest.raises(ValueError, match="frequency_set"):
        o.frequency_set = "gabor"


def test_complex_jets_equal_direct_convolution():
    w, h = 80, 60
    ex = rec.GaborJetExtractor(rec.JetOptions(w, h))
    lay = ex.layout
    img = texture(w, h, 3)
    c = ex.complex_jets(img)
    assert c.shape == (lay.points.shape[0], lay.kernels.shape[0]) and c.dtype == np.complex128
    grey = img.astype(float) - img.mean()
    yy, xx = np.mgrid[0:h, 0:w]
    sigma = lay.options.sigma
    # The fast jets are a circular convolution on a padded torus: equal to the
    # direct sum where the widest kernel's envelope (3 sigma / k_min) stays
    # inside the window, to 1e-6 of the node's magnitude (docs/recognition.md).
    margin = 3 * sigma / lay.kernels[:, 2].min()
    inner = [i for i, (x, y) in enumerate(lay.points)
             if margin <= x <= w - 1 - margin and margin <= y <= h - 1 - margin]
    assert len(inner) >= 2
    worst = 0.0
    for pi_ in inner:
        x, y = lay.points[pi_]
        direct = np.array([np.sum(grey * psi(k, phi, sigma, x - xx, y - yy)) for (_, _, k, phi) in lay.kernels])
        norm = np.linalg.norm(direct)
        assert norm > 1.0
        err = np.max(np.abs(c[pi_] - direct)) / norm
        assert np.isfinite(err)
        worst = max(worst, err)
    assert worst < 1e-6, worst
    # the magnitudes, point-major, in single precision
    mags = ex.jets(img)
    assert mags.dtype == np.float32 and mags.shape == (lay.dimension,)
    np.testing.assert_allclose(mags, np.abs(c).ravel(), rtol=2e-4, atol=1e-4 * np.abs(c).max())


def test_similarity_and_kernel_formulas():
    a = np.array([3.0, 4.0, 0.0])
    b = np.array([4.0, 3.0, 0.0])
    assert rec.jet_similarity(a, b) == pytest.approx(24 / 25, rel=1e-7)
    assert rec.jet_similarity(a, np.zeros(3)) == 0.0
    ex = rec.GaborJetExtractor(rec.JetOptions(40, 30))
    kernels = ex.layout.kernels.shape[0]
    fa, fb = ex.jets(texture(40, 30, 1)), ex.jets(texture(40, 30, 2))
    nodes = fa.size // kernels
    s = [float(np.dot(fa[i * kernels:(i + 1) * kernels], fb[i * kernels:(i + 1) * kernels]) /
               (np.linalg.norm(fa[i * kernels:(i + 1) * kernels]) * np.linalg.norm(fb[i * kernels:(i + 1) * kernels])))
         for i in range(nodes)]
    rho = 4.0
    expect = math.exp(-rho / nodes * sum(1 - x for x in s))
    assert 0 < expect < 1
    assert rec.jet_kernel(fa, fb, kernels, rho) == pytest.approx(expect, rel=1e-6)
    assert rec.jet_kernel(fa, fa, kernels, rho) == pytest.approx(1.0, rel=1e-6)


@pytest.mark.parametrize("kind", ["svm", "nnc"])
def test_recognizer_two_classes_and_model_round_trip(kind):
    w, h = 40, 30
    r = rec.JetRecognizer(rec.JetOptions(w, h), kind=kind)
    assert r.kind == kind and not r.trained
    train = [(grating(w, h, 0.0, 7, s), 0) for s in range(6)] + [(grating(w, h, math.pi / 2, 7, s), 1) for s in range(6)]
    feats = np.stack([r.features(im) for im, _ in train])
    assert feats.shape == (12, r.layout.dimension)
    # node-normalised: every node's magnitude vector has unit length
    k = r.layout.kernels.shape[0]
    np.testing.assert_allclose(np.linalg.norm(feats[0].reshape(-1, k), axis=1), 1.0, rtol=1e-5)
    r.train(feats, [c for _, c in train], ["horizontal", "vertical"])
    assert r.trained and r.class_names == ["horizontal", "vertical"]
    test = [(grating(w, h, 0.1, 7, 100 + s), 0) for s in range(5)] + [(grating(w, h, math.pi / 2 - 0.1, 7, 100 + s), 1)
                                                                      for s in range(5)]
    pred = [r.predict(im) for im, _ in test]
    assert pred == [c for _, c in test]
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "model.yml.gz")
        r.save(path)
        back = rec.JetRecognizer.load(path)
        assert back.kind == kind and back.class_names == r.class_names
        assert back.layout.description() == r.layout.description()
        assert [back.predict(im) for im, _ in test] == pred
        assert [back.predict_features(r.features(im)) for im, _ in test] == pred


def test_cascade_detector_stock_and_blank_image():
    d = rec.CascadeDetector("haarcascade_frontalface_default")
    assert d.window == (24, 24)
    assert str(d.file).endswith("haarcascade_frontalface_default.xml")
    out = d.detect(np.full((120, 160), 128, np.uint8))
    assert out["boxes"].shape == (0, 4) and out["neighbors"] == [] and out["weights"] == []


def test_errors():
    r = rec.JetRecognizer(rec.JetOptions(40, 30))
    with pytest.raises(ValueError, match="kind must be"):
        rec.JetRecognizer(rec.JetOptions(40, 30), kind="knn")
    with pytest.raises(ValueError, match="'features'.*shape"):
        r.train(np.zeros((3, 7)), [0, 1, 1], ["a", "b"])
    with pytest.raises(ValueError, match="'features'"):
        r.train(np.zeros((2, r.layout.dimension), complex), [0, 1], ["a", "b"])
    with pytest.raises(ValueError):  # another window size than the layout's
        r.features(np.zeros((60, 80), np.uint8))
    with pytest.raises(ValueError):  # not trained
        r.predict(texture(40, 30, 1))
    with pytest.raises(ValueError, match="'a'"):
        rec.jet_similarity(np.zeros((2, 2)), np.zeros(4))
    with pytest.raises(ValueError):
        rec.jet_layout(rec.JetOptions(0, 30))
    with pytest.raises(OSError):
        rec.JetRecognizer.load("/nonexistent/model.yml")
    with pytest.raises(horopter.IoError):
        rec.CascadeDetector("/nonexistent/cascade.xml")
    with pytest.raises(ValueError, match="'image'"):
        rec.CascadeDetector("haarcascade_frontalface_default").detect(np.zeros((10, 10), complex))
