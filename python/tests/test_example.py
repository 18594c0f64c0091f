"""The example script runs and writes a PNG (skipped without matplotlib)."""
import os
import subprocess
import sys

import pytest

from conftest import REPO


def test_example_writes_png(tmp_path):
    pytest.importorskip("matplotlib")
    script = os.path.join(REPO, "python", "examples", "soc_and_operating_points.py")
    out = tmp_path / "fig.png"
    env = dict(os.environ, MPLCONFIGDIR=str(tmp_path / "mpl"))
    env["PYTHONPATH"] = os.pathsep.join(p for p in (os.path.join(REPO, "python"),
                                                   env.get("PYTHONPATH")) if p)
    for vehicle in ("power-split", "conventional"):
        p = subprocess.run([sys.executable, script, vehicle, "--out", str(out)], cwd=tmp_path,
                           env=env, capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stderr
        data = out.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000
        out.unlink()
    assert sorted(os.listdir(tmp_path)) == ["mpl"]  # nothing else left behind
