"""examples/python/stereo_logpolar.py runs, writes its plot and recovers the
rendered plane (RMS depth residual below 1 cm at 1.5 m)."""

import os
import re
import subprocess
import sys

import pytest

pytest.importorskip("horopter.stereo", reason="the library was built without the stereo module")
pytest.importorskip("horopter.binocular", reason="the library was built without the binocular module")

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "examples", "python", "stereo_logpolar.py")


def test_stereo_logpolar_example(tmp_path):
    out = tmp_path / "plot.png"
    r = subprocess.run([sys.executable, SCRIPT, "--out", str(out)], check=True, capture_output=True, text=True)
    m = re.search(r"(\d+) matches, (\d+) points in front of the rig, .* RMS distance to the true plane ([0-9.]+) m",
                  r.stdout)
    assert m, r.stdout
    assert int(m.group(1)) >= 200 and int(m.group(2)) == int(m.group(1))
    assert float(m.group(3)) < 0.01
    assert out.stat().st_size > 10_000


def test_sim_slam_example(tmp_path):
    pytest.importorskip("horopter.sim", reason="the library was built without the sim module")
    pytest.importorskip("horopter.slam", reason="the library was built without the slam module")
    script = os.path.join(HERE, "..", "..", "examples", "python", "sim_slam.py")
    out = tmp_path / "sim_slam.png"
    r = subprocess.run([sys.executable, script, "--frames", "80", "--out", str(out)], check=True, capture_output=True,
                       text=True)
    m = re.search(r"80 frames, ([0-9.]+) m: ATE RMSE ([0-9.]+) cm \(([0-9.]+) % of the path\).* (\d+) features in the map",
                  r.stdout)
    assert m, r.stdout
    assert float(m.group(1)) > 3.0  # 4 s of the corridor loop
    assert float(m.group(3)) < 1.0  # the error-state filter's target, 1 % of the path
    assert int(m.group(4)) >= 40
    assert out.stat().st_size > 20_000
