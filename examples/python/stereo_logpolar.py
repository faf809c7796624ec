#!/usr/bin/env python3
"""A synthetic rectified stereo pair of a slanted textured plane, matched with
ZNCC, triangulated with covariance and shown in the binocular (σ, τ) plane of
the 3D log-polar model; writes a PNG with matplotlib.

  PYTHONPATH=build/python /usr/bin/python3 examples/python/stereo_logpolar.py --out stereo_logpolar.png

(examples/python/sim_slam.py runs the SLAM on a sim sequence.)
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import horopter.binocular as bino  # noqa: E402
import horopter.stereo as st  # noqa: E402

F, B, W, H = 400.0, 0.12, 320, 240  # focal (px), baseline (m), image size
Z0, SLOPE = 1.5, 0.4  # the plane Z = Z0 + SLOPE·X (left camera frame, m)


def render_pair(rng):
    """Left and right images of the plane Z = z0 + slope·X, textured in the left image's coordinates."""
    cx, cy = W / 2, H / 2
    tex = rng.uniform(0, 255, (H, W + 80))
    k = np.array([1, 4, 6, 4, 1.0]) / 16
    tex = np.apply_along_axis(lambda r: np.convolve(r, k, "same"), 1, tex)
    tex = np.apply_along_axis(lambda c: np.convolve(c, k, "same"), 0, tex)
    z0, slope = Z0, SLOPE
    left = tex[:, :W]
    right = np.zeros((H, W))
    xs = np.arange(W + 80, dtype=np.float64)
    for y in range(H):
        # a left pixel x sees depth Z(x) and appears in the right image at x − fB/Z
        X_over_Z = (xs - cx) / F
        Z = z0 / (1 - slope * X_over_Z)
        xr = xs - F * B / Z
        right[y] = np.interp(np.arange(W), xr, tex[y])
    Q = np.array([[1, 0, 0, -cx], [0, 1, 0, -cy], [0, 0, 0, F], [0, 0, 1 / B, 0]])
    return left.astype(np.uint8), right.astype(np.uint8), Q


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="stereo_logpolar.png")
    a = ap.parse_args()
    left, right, Q = render_pair(np.random.default_rng(1))
    pts = st.shi_tomasi_corners(left, max_corners=400)
    matches, stats = st.match_rectified(left, right, pts, st.ZnccParams(d_min=10, d_max=60))
    X, cov = st.triangulate_disparity(Q, np.c_[matches["left"], matches["disparity"]], sigma_px=0.5)
    # the rectified left camera: head frame = left camera shifted by B/2 along x
    rig = bino.StereoRig.from_calibration(np.eye(3), [-B, 0.0, 0.0])
    b, status = bino.BinocularFrame(rig).to_binocular_points(X)
    ok = status == 0
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].imshow(left, cmap="gray")
    ax[0].scatter(matches["left"][:, 0], matches["left"][:, 1], c=matches["disparity"], s=6, cmap="viridis")
    ax[0].set_title(f"{stats['matched']} ZNCC matches of {len(pts)} corners")
    sd = np.sqrt(cov[:, 2, 2])
    sc = ax[1].scatter(b[ok, 0], b[ok, 1], c=sd[ok], s=8, cmap="magma")
    ax[1].set_xlabel("σ (rad)")
    ax[1].set_ylabel("τ")
    ax[1].set_title("binocular coordinates (colour: depth std, m)")
    fig.colorbar(sc, ax=ax[1])
    fig.tight_layout()
    fig.savefig(a.out, dpi=80)
    residual = np.sqrt(np.mean((X[:, 2] - SLOPE * X[:, 0] - Z0) ** 2))
    print(f"{stats['matched']} matches, {ok.sum()} points in front of the rig, "
          f"depth {X[:, 2].min():.2f}..{X[:, 2].max():.2f} m, RMS distance to the true plane {residual:.4f} m -> {a.out}")


if __name__ == "__main__":
    main()
