#!/usr/bin/env python3
"""The demo's tests (apps/demo, docs/demo.md).

  check_demo.py run WORKDIR DEMO...     runs `DEMO... --out WORKDIR/out --quiet` (DEMO...: the command, e.g.
                                        `build/apps/horopter/horopter demo`) into a fresh folder and checks
                                        the exit status (0), that every file of summary.json's list exists
                                        and is not empty, that summary.json's figures are each inside their
                                        bound (value <= bound for kind max, >= for kind min; a null value
                                        fails), that the PNGs decode as PNG and index.html names each
                                        image and script it needs.
  check_demo.py bad-input WORKDIR DEMO... bad command lines: exit status 1, one line on stderr naming the
                                        problem, nothing written (a non-empty --out without --overwrite,
                                        --out naming a file, a missing or malformed --scene, no --out).
"""
import json
import os
import shutil
import subprocess
import sys

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
EXPECTED = ["summary.json", "index.html", "trajectory.tum", "trajectory_no_landmarks.tum", "ground_truth.tum",
            "map.ply", "landmarks.json", "landmarks.csv", "timings.csv", "trajectory_landmarks.png",
            "trajectory_no_landmarks.png", "covariance_trace.png", "position_error.png", "cyclopean.png", "centring_error.png",
            "narrow_view.png", "confusion.png", "recognition_windows.png", "three.min.js", "OrbitControls.js"]
FIGURES = ["ate_with_landmarks_m", "ate_without_landmarks_m", "ate_ratio_with_over_without", "landmark_resightings",
           "motor_error_max", "gaze_settling_s", "gaze_rms_last_second_px",
           "recognition_accuracy", "cyclopean_points", "slam_without_landmarks_ms_per_frame",
           "slam_with_landmarks_ms_per_frame", "wall_time_s",
           # the kidnap and the relocalisation from landmarks
           "kidnap_lost_after_frames", "kidnap_relocalised_after_frames", "kidnap_fix_landmarks",
           "kidnap_fix_position_error_m", "kidnap_fix_heading_error_deg", "kidnap_position_error_30_frames_after_fix_m",
           "kidnap_rotation_error_30_frames_after_fix_deg",
           "kidnap_landmarks_max_error_after_fix_m", "kidnap_trace_ratio_10_frames_after_fix",
           "kidnap_points_only_mean_error_after_m",
           "ate_with_landmarks_before_kidnap_m", "ate_without_landmarks_before_kidnap_m",
           "ate_ratio_before_kidnap_with_over_without",
           # the drift bound: landmarks re-sighted after >= 2 s out of sight
           "resighting_trace_ratio_max",
           # the landmark map: every poster seen once, nothing else
           "landmark_map_posters_seen", "landmark_map_minus_posters_seen", "landmark_map_missing_posters",
           "landmark_map_duplicates", "landmark_map_spurious"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)


def run(demo, work):
    fresh(work)
    out = os.path.join(work, "out")
    p = subprocess.run(demo + ["--out", out, "--quiet"], capture_output=True, text=True, timeout=560)
    sys.stdout.write(p.stdout)
    sys.stdout.write(p.stderr)
    summary_path = os.path.join(out, "summary.json")
    if not os.path.isfile(summary_path):
        fail("no summary.json (exit status %d)" % p.returncode)
    with open(summary_path) as f:
        s = json.load(f)
    if sorted(s["files"]) != sorted(EXPECTED):
        fail("summary.json's file list differs: %s" % s["files"])
    for name in EXPECTED:
        path = os.path.join(out, name)
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            fail("missing or empty: " + name)
        if name.endswith(".png"):
            with open(path, "rb") as f:
                if f.read(8) != PNG_MAGIC:
                    fail("not a PNG: " + name)
    figures = {f["name"]: f for f in s["figures"]}
    for name in FIGURES:
        if name not in figures:
            fail("summary.json has no figure " + name)
    bad = []
    for f in s["figures"]:
        v, b = f["value"], f["bound"]
        inside = v is not None and (v <= b if f["kind"] == "max" else v >= b)
        print("%-40s %12s  %s %-10g %s" % (f["name"], "null" if v is None else "%.6g" % v,
                                           "<=" if f["kind"] == "max" else ">=", b, "ok" if inside else "OUT"))
        if inside != f["ok"]:
            bad.append(f["name"] + " (its ok flag disagrees)")
        if not inside:
            bad.append(f["name"])
    if s["ok"] != (not bad):
        bad.append("summary ok flag")
    # the trajectories: one pose per tour frame, the same time stamps
    def poses(name):
        with open(os.path.join(out, name)) as f:
            return [l.split() for l in f if l.strip() and not l.startswith("#")]
    est, no_lmk, truth = poses("trajectory.tum"), poses("trajectory_no_landmarks.tum"), poses("ground_truth.tum")
    if not (len(est) == len(no_lmk) == len(truth) == s["scene"]["tour_frames"]):
        fail("trajectory lengths %d, %d, %d against %d tour frames" % (len(est), len(no_lmk), len(truth),
                                                                      s["scene"]["tour_frames"]))
    if any(len(r) != 8 for r in est + truth) or any(a[0] != b[0] for a, b in zip(est, truth)):
        fail("malformed TUM rows or time stamps that differ")
    with open(os.path.join(out, "index.html")) as f:
        html = f.read()
    for name in EXPECTED:
        if name.endswith(".png") and 'src="%s"' % name not in html:
            fail("index.html does not show " + name)
    for script in ("three.min.js", "OrbitControls.js"):
        if 'src="%s"' % script not in html:
            fail("index.html does not load " + script)
    if "http://" in html.replace("http://www.w3.org", "") or "https://" in html:
        fail("index.html refers to the network")
    if bad:
        fail("outside their bounds: " + ", ".join(bad))
    if p.returncode != 0:
        fail("exit status %d with every figure inside its bound" % p.returncode)
    print("ok: %d files, %d figures inside their bounds, wall time %.1f s" % (len(EXPECTED), len(s["figures"]),
                                                                              s["wall_time_s"]))


def expect_refusal(demo, args, what, must_name, keep=None):
    p = subprocess.run(demo + args, capture_output=True, text=True, timeout=60)
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    if p.returncode != 1:
        fail("%s: exit status %d, not 1 (stderr: %s)" % (what, p.returncode, p.stderr))
    if len(lines) != 1 or "error" not in lines[0] or must_name not in lines[0]:
        fail("%s: not one line naming %r: %r" % (what, must_name, p.stderr))
    if keep is not None:
        folder, before = keep
        if sorted(os.listdir(folder)) != before:
            fail("%s: the folder changed: %s" % (what, sorted(os.listdir(folder))))
    print("ok: %s -> %s" % (what, lines[0]))


def bad_input(demo, work):
    fresh(work)
    out = os.path.join(work, "full")
    os.makedirs(out)
    with open(os.path.join(out, "mine.txt"), "w") as f:
        f.write("not the demo's\n")
    expect_refusal(demo, ["--out", out], "non-empty --out without --overwrite", "not empty",
                   keep=(out, ["mine.txt"]))
    a_file = os.path.join(work, "a_file")
    with open(a_file, "w") as f:
        f.write("x\n")
    expect_refusal(demo, ["--out", a_file], "--out naming a file", "not a folder", keep=(work, ["a_file", "full"]))
    empty = os.path.join(work, "empty")
    bad_scene = os.path.join(work, "bad_scene.json")
    with open(bad_scene, "w") as f:
        f.write('{"description": "x", "world": {"objects": [}\n')
    expect_refusal(demo, ["--out", empty, "--scene", bad_scene], "malformed --scene", "malformed JSON")
    if os.path.exists(empty):
        fail("malformed --scene: the output folder was created")
    no_world = os.path.join(work, "no_world.json")
    with open(no_world, "w") as f:
        f.write('{"description": "x"}\n')
    expect_refusal(demo, ["--out", empty, "--scene", no_world], "--scene without a world", "world")
    if os.path.exists(empty):
        fail("--scene without a world: the output folder was created")
    expect_refusal(demo, ["--out", empty, "--scene", os.path.join(work, "missing.json")], "missing --scene",
                   "cannot open")
    if os.path.exists(empty):
        fail("missing --scene: the output folder was created")
    expect_refusal(demo, [], "no --out", "--out")


def main():
    if len(sys.argv) < 4 or sys.argv[1] not in ("run", "bad-input"):
        print(__doc__)
        sys.exit(2)
    (run if sys.argv[1] == "run" else bad_input)(sys.argv[3:], sys.argv[2])


if __name__ == "__main__":
    main()
