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
