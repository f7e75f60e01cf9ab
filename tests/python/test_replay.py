"""replay() against `hriprox replay`: the same frames.csv columns (at frames.csv's 9 digits),
the same events.json and summary.json, per backend and with speed and separation."""

import csv
import json

import numpy as np
import pytest

import hriprox
from conftest import MODELS, run_cli

CROSSING = MODELS / "scenarios" / "crossing.yaml"
TIMING = {"frame_us", "query_us", "frame_cpu_us"}  # wall and CPU times differ from run to run


def g9(v):
    return "" if not np.isfinite(v) else "%.9g" % v


def cli_replay(tmp_path, *args):
    out = tmp_path / "out"
    run_cli("replay", CROSSING, "--no-plots", "--out", out, *args)
    with open(out / "frames.csv") as f:
        rows = list(csv.reader(f))
    events = json.loads((out / "events.json").read_text())
    summary = json.loads((out / "summary.json").read_text())
    return rows, events, summary


def without_timing(summary):
    return {k: v for k, v in summary.items() if not k.endswith("time_s")}


@pytest.mark.parametrize("backend,separation", [("analytic", False), ("analytic", True), ("fcl", False),
                                                ("bullet_2380", False)])
def test_replay_equals_the_cli(tmp_path, backend, separation):
    args = ["--backend", backend] + (["--separation"] if separation else [])
    rows, events, summary = cli_replay(tmp_path, *args)
    r = hriprox.replay(str(CROSSING), backend=backend, separation=separation)
    header, body = rows[0], rows[1:]
    assert list(r["frames"]) == header  # same columns, same order
    assert len(body) == len(r["frames"]["time"]) == summary["frames"]
    for j, name in enumerate(header):
        if name in TIMING:
            continue
        col = r["frames"][name]
        ours = [g9(v) for v in col] if col.dtype.kind == "f" else [str(v) for v in col]
        if name == "pair_tests":
            ours = ["%d" % v for v in col]
        assert ours == [row[j] for row in body], name
    assert r["events"] == events["events"]
    assert without_timing(r["summary"]) == without_timing(summary)
    assert r["backend"] == backend and r["scenario"] == "crossing" and r["period"] == 0.05
    assert r["monitors"] == ["robot"] and r["actors"] == ["robot", "human"]


def test_replay_options():
    open_loop = hriprox.replay(str(CROSSING), closed_loop=False, record_radii=False, traces=["human/hips.py"])
    cols = open_loop["frames"]
    assert "robot/S1" not in cols and "human/hips.py:rate" in cols
    assert cols["state"].dtype.kind == "U" and set(cols["state"]) == {"RUN", "STOP"}
    stops = open_loop["summary"]["monitors"][0]["stop_intervals"]
    assert stops and stops[0]["reason"] == "warming_up"


def test_replay_errors(tmp_path):
    with pytest.raises(hriprox.InputError) as e:
        hriprox.replay(str(tmp_path / "missing.yaml"))
    assert e.value.source.endswith("missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text(CROSSING.read_text().replace("period: 0.05", "period: -1"))
    with pytest.raises(hriprox.InputError) as e:
        hriprox.replay(str(bad))
    assert e.value.source == str(bad) and e.value.line == 8 and e.value.field == "period"
    with pytest.raises(hriprox.InputError):
        hriprox.replay(str(CROSSING), traces=["human/no_such_coordinate"])
