"""horopter.sim and horopter.slam: frames rendered into NumPy arrays are the
`horopter sim` program's frames (pixel for pixel) with its ground truth; the
SLAM filter stepped from Python follows the sim's truth, refuses bad input
without changing, and runs in threads (the GIL released) with the serial
results."""

import json
import os
import subprocess
import threading

import numpy as np
import pytest

pytest.importorskip("horopter.sim", reason="the library was built without the sim module")
pytest.importorskip("horopter.slam", reason="the library was built without the slam module")

import horopter  # noqa: E402
import horopter.sim as sim  # noqa: E402
import horopter.slam as slam  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "..", "examples", "sim", "scenes")
CORRIDOR = os.path.join(SCENES, "corridor_loop.json")
CACHE = os.environ.get("HOROPTER_DATA_CACHE", "")


def quaternion_matrix(x, y, z, w):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


@pytest.fixture(scope="module")
def corridor():
    return sim.Simulator(CORRIDOR, data_cache=CACHE)


@pytest.fixture(scope="module")
def frames(corridor):
    """The corridor loop's first 40 frames with what the filter needs."""
    li, ri = corridor.stereo_pair
    out = []
    for i in range(40):
        f = corridor.render(i)
        out.append((f.time, f.images[li], f.images[ri], f.head_T_cameras[li], f.head_T_cameras[ri], f.world_T_head))
    return out


def test_frames_are_the_horopter_sim_programs(corridor, tmp_path):
    exe = os.environ.get("HOROPTER_PROGRAM")
    if not exe:
        pytest.skip("the horopter program was not built")
    import matplotlib.image
    subprocess.run([exe, "sim", "--scene", CORRIDOR, "--out", str(tmp_path), "--frames", "3", "--depth", "none",
                    "--data-cache", CACHE, "--quiet"], check=True)
    truth = [l.split() for l in open(tmp_path / "groundtruth.txt") if not l.startswith("#")]
    assert corridor.cameras == ["left", "right"]
    for i in range(3):
        f = corridor.render(i)
        assert f.index == i and f.time == pytest.approx(i / corridor.fps, abs=1e-12)
        assert f.images[0].shape == (480, 640, 3) and f.images[0].dtype == np.uint8
        assert f.depths[0].shape == (480, 640) and f.depths[0].dtype == np.float32
        for k, name in enumerate(corridor.cameras):
            png = matplotlib.image.imread(str(tmp_path / name / f"{i:06d}.png"))  # RGB floats in [0, 1]
            rgb = np.rint(png[:, :, :3] * 255).astype(np.uint8)
            assert np.array_equal(rgb, f.images[k][:, :, ::-1]), (i, name)
            assert np.array_equal(f.image(name), f.images[k])
        T = f.world_T_head.matrix()
        t, q = np.array(truth[i][1:4], float), np.array(truth[i][4:8], float)
        assert np.abs(T[:3, 3] - t).max() < 2e-9
        assert np.abs(T[:3, :3] - quaternion_matrix(*q)).max() < 4e-9
        assert f.joints["tilt"] == pytest.approx(np.radians(-5), abs=1e-12)
        assert f.encoders is None  # an open-loop frame
    with pytest.raises(horopter.InvalidArgument):
        corridor.render(corridor.frames)
    with pytest.raises(horopter.InvalidArgument, match="no camera of that name"):
        corridor.render(0).image("centre")


def test_scene_errors():
    with pytest.raises(horopter.IoError):
        sim.Simulator("/nonexistent/scene.json")


def test_driven_head_reaches_its_command():
    s = sim.Simulator(os.path.join(SCENES, "foveation_moving_object.json"), data_cache=CACHE)
    for _ in range(30):
        f = s.step({"pan": 0.2})
    assert f.joints["pan"] == pytest.approx(0.2, abs=1e-9)  # 200 deg/s, 2000 deg/s^2: 1.5 s is enough
    assert f.encoders["pan"] == pytest.approx(0.2, abs=np.radians(0.01))  # quantised to 0.01 deg
    with pytest.raises(horopter.InvalidArgument, match="unknown joint"):
        s.step({"yaw": 0.1})
    with pytest.raises(ValueError, match="joint 'pan' must be a number"):
        s.step({"pan": "fast"})
    with pytest.raises(horopter.InvalidArgument, match="must be a number"):
        s.step({"tilt": None})
    assert s.step({"pan": np.float32(0.2)}).joints["pan"] == pytest.approx(0.2, abs=1e-6)


def run(frames, options=None):
    first = frames[0]
    cal = sim.Simulator(CORRIDOR, data_cache=CACHE).stereo_calibration()
    f = slam.StereoSlam(cal, options, world_T_head=first[5])
    poses, prev = [], first[0]
    for time, left, right, hl, hr, _ in frames:
        rep = f.process(left, right, time - prev, head_T_left=hl, head_T_right=hr)
        prev = time
        poses.append((time, f.world_T_head))
    return f, poses, rep


def test_slam_follows_the_truth(frames):
    f, poses, rep = run(frames)
    e = slam.evaluate_trajectory(poses, [(fr[0], fr[5]) for fr in frames])
    assert e["poses"] == 40
    assert e["ate_rmse_m"] < 0.01  # 2 m of the corridor loop: 4 mm measured over 60 frames
    assert rep["accepted"] >= 20
    assert f.frames_processed == 40 and f.variant == "error_state"
    n = len(f.feature_ids)
    assert f.feature_positions.shape == (n, 3) and n >= 20
    P = f.covariance
    assert P.shape == (12 + 3 * n, 12 + 3 * n)  # the error state: 12 head errors, 3 per (Euclidean) feature
    assert np.allclose(P, P.T) and np.all(np.linalg.eigvalsh(f.pose_covariance) > 0)
    assert f.head_parameters.shape == (13,)


def test_options_are_the_files_dict(frames):
    d = slam.default_options()
    assert d["filter"]["max_features"] == 400 and d["front_end"]["evict_unseen_after"] == 0
    f, _, _ = run(frames[:3], {"filter": {"variant": "motor", "max_features": 120}})
    assert f.variant == "motor" and f.options["filter"]["max_features"] == 120
    f, _, _ = run(frames[:2], json.dumps({"filter": {"variant": "quaternion"}}))
    assert f.variant == "quaternion"
    with pytest.raises(horopter.InvalidArgument, match="filter.max_featurs"):
        run(frames[:1], {"filter": {"max_featurs": 3}})
    with pytest.raises(horopter.InvalidArgument, match="max_failures must be >= 1"):
        run(frames[:1], {"filter": {"max_failures": 0}})


def test_bad_input_leaves_the_filter_unchanged(frames):
    f, _, _ = run(frames[:5])
    before = (f.covariance.copy(), f.head_parameters.copy(), f.frames_processed)
    time, left, right, hl, hr, _ = frames[5]
    bad = [
        (lambda: f.process(left[:240], right[:240], 0.05), "does not match the calibration (640x240 vs 640x480)"),
        (lambda: f.process(left.astype(complex), right, 0.05), "got dtype complex128"),
        (lambda: f.process(left[:, :, :2], right, 0.05), "got shape"),
        (lambda: f.process(left, right, 0.05, head_T_left=hl), "or neither"),
        (lambda: f.process(left, right, float("nan")), "dt"),
    ]
    for call, what in bad:
        with pytest.raises(horopter.InvalidArgument) as e:
            call()
        assert what in str(e.value), str(e.value)
        assert np.array_equal(f.covariance, before[0]) and np.array_equal(f.head_parameters, before[1])
        assert f.frames_processed == before[2]


def test_threads_give_the_serial_results(frames):
    _, serial, _ = run(frames[:20])
    results = [None, None]

    def worker(k):
        results[k] = run(frames[:20])[1]

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert [p[0] for p in r] == [p[0] for p in serial]
        assert all(np.array_equal(a[1].matrix(), b[1].matrix()) for a, b in zip(r, serial))


def test_sequence_folder_reads_what_the_sim_wrote(corridor, frames, tmp_path):
    exe = os.environ.get("HOROPTER_PROGRAM")
    if not exe:
        pytest.skip("the horopter program was not built")
    subprocess.run([exe, "sim", "--scene", CORRIDOR, "--out", str(tmp_path), "--frames", "3", "--depth", "none",
                    "--data-cache", CACHE, "--quiet"], check=True)
    seq = slam.SequenceFolder(tmp_path)
    assert len(seq) == 3 and seq.has_rig
    assert seq.calibration.image_size == (640, 480)
    li, ri = corridor.stereo_pair
    for i in range(3):
        time, left, right, hl, hr, world_T_head = frames[i]
        fr = seq[i]
        assert fr["index"] == i and fr["time"] == pytest.approx(time, abs=1e-9) and seq.time(i) == fr["time"]
        assert fr["left"].shape == (480, 640) and fr["left"].dtype == np.uint8
        # OpenCV's BGR -> grey weights (fixed point: within one level)
        grey = np.rint(left[:, :, 2] * 0.299 + left[:, :, 1] * 0.587 + left[:, :, 0] * 0.114)
        assert np.abs(fr["left"].astype(int) - grey).max() <= 1
        assert np.abs(fr["head_T_left"].matrix() - hl.matrix()).max() < 1e-9
        assert np.abs(fr["head_T_right"].matrix() - hr.matrix()).max() < 1e-9
        t, M = seq.ground_truth[i]
        assert t == pytest.approx(time, abs=1e-9) and np.abs(M.matrix() - world_T_head.matrix()).max() < 1e-8
    assert seq[-1]["index"] == 2
    with pytest.raises(IndexError):
        seq[3]
    with pytest.raises(horopter.IoError):
        slam.SequenceFolder(tmp_path / "missing")


def test_map_and_trajectory_files(frames, tmp_path):
    f, poses, _ = run(frames[:10])
    f.save_map(str(tmp_path / "map.bin"))
    m = slam.load_map(str(tmp_path / "map.bin"))
    assert m["variant"] == "error_state" and m["frame"] == 9  # the last frame's index
    assert m["feature_ids"] == f.feature_ids and m["feature_parameters"].shape == (len(f.feature_ids), 6)
    assert np.array_equal(m["covariance"], f.covariance) and np.array_equal(m["head_parameters"], f.head_parameters)
    assert np.allclose(m["feature_parameters"][:, :3], f.feature_positions, rtol=0, atol=1e-12)
    f.write_map_ply(str(tmp_path / "map.ply"))
    assert f"element vertex {len(f.feature_ids)}" in open(tmp_path / "map.ply").read()
    slam.write_tum(str(tmp_path / "traj.tum"), poses)
    back = slam.read_tum(tmp_path / "traj.tum")
    assert len(back) == len(poses)
    for (t0, M0), (t1, M1) in zip(poses, back):
        assert t1 == pytest.approx(t0, abs=1e-9) and np.abs(M0.matrix() - M1.matrix()).max() < 1e-8
    with pytest.raises(horopter.IoError):
        slam.load_map(str(tmp_path / "missing.bin"))
    (tmp_path / "bad.bin").write_bytes(b"not a map")
    with pytest.raises(horopter.IoError):
        slam.load_map(str(tmp_path / "bad.bin"))


def test_landmark_stage_from_the_options(frames):
    if not hasattr(horopter._horopter, "recognition"):
        pytest.skip("the recognition module was not built")
    opts = {"front_end": {"landmarks": {"cascade": "haarcascade_frontalface_default", "every": 1}}}
    f, _, rep = run(frames[:3], opts)
    assert f.has_landmark_stage and not f.lost
    assert rep["landmarks"]["ran"] and rep["landmarks"]["detections"] == 0  # no faces in the corridor
    assert f.landmarks == []
    g, _, rep = run(frames[:2])
    assert not g.has_landmark_stage and not rep["landmarks"]["ran"]
    with pytest.raises(horopter.IoError):
        run(frames[:1], {"front_end": {"landmarks": {"cascade": "/nonexistent/cascade.xml"}}})
