#!/usr/bin/env python3
"""Plots foveation_loop's CSV files (needs matplotlib):
    python3 examples/foveation/plot_foveation.py OUT_DIR
writes OUT_DIR/centring_error.png (the object's distance from the left narrow
principal point over time, per law) and OUT_DIR/commands.png (commands and
encoders per joint, per law)."""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    err = defaultdict(lambda: ([], []))
    with open(f"{out}/errors.csv") as f:
        for row in csv.DictReader(f):
            t, e = err[row["law"]]
            t.append(float(row["t"]))
            e.append(float(row["narrow_left_px"]))
    fig, ax = plt.subplots(figsize=(8, 4))
    for law, (t, e) in err.items():
        ax.plot(t, e, label=law)
    ax.axhline(6.4, color="k", linestyle="--", linewidth=0.8, label="1 % of the narrow width")
    ax.set_yscale("log")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("distance from the narrow principal point (px)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/centring_error.png", dpi=100)

    cmd = defaultdict(lambda: ([], [], []))
    with open(f"{out}/commands.csv") as f:
        for row in csv.DictReader(f):
            t, c, q = cmd[(row["law"], row["joint"])]
            t.append(float(row["t"]))
            c.append(float(row["command_rad_s"]))
            q.append(float(row["encoder_rad"]))
    joints = ["pan", "tilt", "vergence_left", "vergence_right"]
    laws = list(err)
    fig, axes = plt.subplots(len(joints), 1, figsize=(8, 9), sharex=True)
    for ax, j in zip(axes, joints):
        for law in laws:
            t, c, q = cmd[(law, j)]
            ax.plot(t, c, label=f"{law} command (rad/s)")
            ax.plot(t, q, linestyle="--", label=f"{law} encoder (rad)")
        ax.set_ylabel(j)
    axes[0].legend(fontsize=7, ncol=2)
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(f"{out}/commands.png", dpi=100)


if __name__ == "__main__":
    main(sys.argv[1])
