#!/usr/bin/env python3
"""The sim renders a sequence into NumPy arrays, the stereo EKF SLAM runs on
it frame by frame, and matplotlib draws the estimate against the truth: the
top view of both trajectories with the map's features, and the position
error with the filter's 3-sigma bound over time.

  PYTHONPATH=build/python /usr/bin/python3 examples/python/sim_slam.py --frames 200 --out sim_slam.png

The scene defaults to examples/sim/scenes/corridor_loop.json; its photo
textures come from the data cache (scripts/fetch-data.sh, or --data-cache).
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import horopter.sim as sim  # noqa: E402
import horopter.slam as slam  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", default=os.path.join(HERE, "..", "sim", "scenes", "corridor_loop.json"))
    ap.add_argument("--frames", type=int, default=200, help="frames to run (default 200; the scene's all: 0)")
    ap.add_argument("--variant", default="error_state", choices=["error_state", "quaternion", "motor"])
    ap.add_argument("--data-cache", default="", help="folder of the photo textures (default: $HOROPTER_DATA_CACHE)")
    ap.add_argument("--out", default="sim_slam.png")
    a = ap.parse_args()

    world = sim.Simulator(a.scene, data_cache=a.data_cache)
    for w in world.warnings:
        print("note:", w)
    li, ri = world.stereo_pair
    n = world.frames if a.frames <= 0 else min(a.frames, world.frames)
    first = world.render(0)
    filt = slam.StereoSlam(world.stereo_calibration(), {"filter": {"variant": a.variant}},
                           world_T_head=first.world_T_head)
    est, truth, sigma, prev = [], [], [], first.time
    for i in range(n):
        f = first if i == 0 else world.render(i)
        filt.process(f.images[li], f.images[ri], f.time - prev,
                     head_T_left=f.head_T_cameras[li], head_T_right=f.head_T_cameras[ri])
        prev = f.time
        est.append((f.time, filt.world_T_head))
        truth.append((f.time, f.world_T_head))
        sigma.append(np.sqrt(np.trace(filt.pose_covariance[3:, 3:])))
    e = slam.evaluate_trajectory(est, truth)
    print(f"{n} frames, {e['path_length_m']:.2f} m: ATE RMSE {e['ate_rmse_m'] * 100:.2f} cm "
          f"({e['ate_rmse_percent_of_path']:.2f} % of the path), final error {e['final_position_error_m'] * 100:.2f} cm, "
          f"{len(filt.feature_ids)} features in the map")

    t = np.array([p[0] for p in est])
    pe = np.array([p[1].matrix()[:3, 3] for p in est])
    pt = np.array([p[1].matrix()[:3, 3] for p in truth])
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    ax[0].plot(pt[:, 0], pt[:, 1], "k-", label="truth")
    ax[0].plot(pe[:, 0], pe[:, 1], "r--", label=f"SLAM ({a.variant})")
    X = filt.feature_positions
    ax[0].scatter(X[:, 0], X[:, 1], s=3, c="tab:blue", label="map features")
    ax[0].set_xlabel("x (m)")
    ax[0].set_ylabel("y (m)")
    ax[0].set_aspect("equal")
    ax[0].legend(loc="best", fontsize=8)
    ax[0].set_title("top view")
    ax[1].plot(t, np.linalg.norm(pe - pt, axis=1) * 100, "r-", label="|position error|")
    ax[1].plot(t, 3 * np.array(sigma) * 100, "k:", label="3 sigma (trace of the position covariance)")
    ax[1].set_xlabel("t (s)")
    ax[1].set_ylabel("cm")
    ax[1].legend(loc="best", fontsize=8)
    ax[1].set_title("position error")
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
