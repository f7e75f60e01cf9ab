"""tools/examples/clearance_map.py runs, writes a PNG, and its grid is the service's clearance."""

import subprocess
import sys

import numpy as np

from conftest import EXAMPLES, pa10_scene


def test_clearance_map_example(tmp_path, pa10, gypsy18):
    png, data = tmp_path / "map.png", tmp_path / "map.npz"
    done = subprocess.run([sys.executable, str(EXAMPLES / "clearance_map.py"), "--out", str(png), "--grid", "15",
                           "--data", str(data)], capture_output=True, text=True, check=True)
    assert "15 x 15 configurations" in done.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10000
    saved = np.load(data)
    assert list(saved["joints"]) == ["S1", "S2"]
    service, robot, start, _, _ = pa10_scene(pa10, gypsy18)
    xs, ys = saved["x"], saved["y"]
    assert xs[0] == pa10.lower[0] and xs[-1] == pa10.upper[0] and ys[0] == pa10.lower[1]
    for r, c in [(0, 0), (7, 3), (14, 14), (5, 11)]:
        q = start.copy()
        q[0], q[1] = xs[c], ys[r]
        assert saved["clearance"][r, c] == service.clearance(robot, q)["distance"]
    # The arm swinging through the operator at S2 = -60 deg comes within the margin somewhere.
    assert saved["clearance"].min() < 0.15 < saved["clearance"].max()


def test_clearance_map_rejects_an_unknown_joint(tmp_path):
    done = subprocess.run([sys.executable, str(EXAMPLES / "clearance_map.py"), "--out", str(tmp_path / "x.png"),
                           "--joints", "S1", "elbow"], capture_output=True, text=True)
    assert done.returncode == 2 and "elbow is not a PA-10 joint" in done.stderr
