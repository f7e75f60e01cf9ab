"""hriprox.testing.cases: the exact reference cases of hriprox::testing as arrays — the same rows
as `hriprox cases` (17 digits), per-class-and-scale reproducibility, the analytic routine within
its contract of the exact distances, and the input checks."""

import io

import numpy as np
import pytest

import hriprox
import hriprox.testing
from conftest import run_cli


def cli_cases(tmp_path, *args):
    out = tmp_path / "cases.csv"
    run_cli("cases", *args, "--out", out)
    text = out.read_text()
    assert text.startswith("class,scale,ax,ay,az,bx,by,bz,ra,cx,cy,cz,dx,dy,dz,rb,distance\n")
    names = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, usecols=0, dtype=str)
    values = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, usecols=range(1, 17))
    return names, values


def test_the_same_rows_as_the_cli(tmp_path):
    c = hriprox.testing.cases(classes=["parallel", "crossing", "touching"], scales=[1e-6, 1.0], count=15, seed=7,
                              max_offset=10.0)
    names, values = cli_cases(tmp_path, "--classes", "parallel,crossing,touching", "--scales", "1e-6,1",
                              "--count", 15, "--seed", 7, "--max-offset", 10)
    assert len(names) == 3 * 2 * 15
    np.testing.assert_array_equal(c["class"], names)
    ours = np.column_stack([c["scale"], c["a"], c["b"], c["ra"], c["c"], c["d"], c["rb"], c["distance"]])
    np.testing.assert_array_equal(ours, values)  # %.17g round-trips every double


def test_shapes_and_defaults():
    c = hriprox.testing.cases(count=3)
    n = 8 * 4 * 3
    assert list(hriprox.testing.case_classes()) == ["generic", "parallel", "nearly_parallel", "colinear",
                                                    "crossing", "shared_end", "zero_length", "touching"]
    assert c["class"].shape == (n,) and c["distance"].shape == (n,)
    for k in "abcd":
        assert c[k].shape == (n, 3) and c[k].dtype == np.float64
    # classes outermost, then the default scales 1e-6, 1e-3, 1, 1e3 m
    assert list(c["class"][::12]) == list(hriprox.testing.case_classes())
    np.testing.assert_array_equal(c["scale"][:12], np.repeat([1e-6, 1e-3, 1.0, 1e3], 3))
    # micrometre pairs moved by up to the default 1e3 m from the origin, a third of them not at all
    micro = np.abs(np.hstack([c["a"], c["b"], c["c"], c["d"]]))[c["scale"] == 1e-6].max(axis=1)
    assert micro.max() <= 1e3 + 1e-5
    assert np.any(micro > 1e-3) and np.any(micro <= 2e-6)


def test_a_subset_reproduces_the_rows_of_the_full_set():
    full = hriprox.testing.cases(count=10, seed=3)
    part = hriprox.testing.cases(classes=["shared_end"], scales=[1e3], count=10, seed=3)
    rows = (full["class"] == "shared_end") & (full["scale"] == 1e3)
    assert rows.sum() == 10
    for k in ("a", "b", "ra", "c", "d", "rb", "distance"):
        np.testing.assert_array_equal(full[k][rows], part[k])
    other = hriprox.testing.cases(classes=["shared_end"], scales=[1e3], count=10, seed=4)
    assert not np.array_equal(other["a"], part["a"])


def test_the_analytic_routine_keeps_its_contract_on_every_class():
    c = hriprox.testing.cases(count=40, seed=11)
    d = hriprox.distance(c["a"], c["b"], c["ra"], c["c"], c["d"], c["rb"])["distance"]
    contract = hriprox.backend_accuracy("analytic")
    scale = hriprox.testing.scene_scale(c)
    error = np.abs(d - c["distance"])
    assert np.all(error <= contract["relative"] * scale + contract["absolute"])
    assert (error / scale).max() <= 1e-15
    # the classes are what they say: touching pairs touch, parallel cores are parallel
    touching = c["class"] == "touching"
    assert np.all(np.abs(c["distance"][touching]) <= 1e-15 * scale[touching])
    # (before the offsets: a pair moved by 1e3 m is the class's pair rounded to doubles there)
    p = hriprox.testing.cases(classes=["parallel"], count=40, seed=11, max_offset=0.0)
    u, v = p["b"] - p["a"], p["d"] - p["c"]
    sine = np.linalg.norm(np.cross(u, v), axis=1) / (np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1))
    assert sine.max() <= 1e-12


def test_a_wrong_routine_is_caught():
    # The check can fail: 1e-12 m at the 1e-6 m scale (1e-6 of the scene scale or more) is
    # outside the analytic contract.
    c = hriprox.testing.cases(classes=["nearly_parallel"], scales=[1e-6], count=20, seed=5)
    d = hriprox.distance(c["a"], c["b"], c["ra"], c["c"], c["d"], c["rb"])["distance"] + 1e-12
    scale = hriprox.testing.scene_scale(c)
    contract = hriprox.backend_accuracy("analytic")
    assert np.any(np.abs(d - c["distance"]) > contract["relative"] * scale + contract["absolute"])


@pytest.mark.parametrize("kwargs, field", [
    ({"classes": ["paralel"]}, "classes"),
    ({"scales": [0.0]}, "scales"),
    ({"scales": [float("nan")]}, "scales"),
    ({"count": -1}, "count"),
    ({"max_offset": -1.0}, "max_offset"),
])
def test_bad_arguments_raise_input_error(kwargs, field):
    with pytest.raises(hriprox.InputError) as e:
        hriprox.testing.cases(**kwargs)
    assert e.value.field == field
    if field == "classes":
        assert "nearly_parallel" in e.value.expected and "paralel" in str(e.value)
