"""Shared helpers of the Python tests: where the repository, the real data, the `hriprox`
command and the C++ reference program are (ctest passes the last two in the environment)."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import hriprox

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "models"
SHARED = REPO.parent / "shared" / "data"


def _program(variable):
    path = os.environ.get(variable)
    if not path or not Path(path).is_file():
        pytest.skip(f"{variable} is not set (run through ctest)")
    return path


def run_cli(*args, stdin=None, check=True):
    """Runs `hriprox ARGS`; returns the completed process (text)."""
    return subprocess.run([_program("HRIPROX_CLI"), *map(str, args)], input=stdin, capture_output=True,
                          text=True, check=check)


def run_reference(*args, stdin=None):
    """Runs the C++ reference program (tests/python/reference.cpp); returns its standard output."""
    done = subprocess.run([_program("HRIPROX_PYTHON_REFERENCE"), *map(str, args)], input=stdin,
                          capture_output=True, text=True, check=True)
    return done.stdout


def g17(x):
    """A number as C's %.17g prints it (what the CLI and the reference print)."""
    return "%.17g" % x


def csv_rows(rows):
    """Rows of numbers as CSV at 17 significant digits (exact for doubles)."""
    return "".join(",".join(g17(v) for v in row) + "\n" for row in rows)


@pytest.fixture(scope="session")
def pa10():
    return hriprox.load_skeleton(str(MODELS / "robots" / "pa10.yaml"))


@pytest.fixture(scope="session")
def gypsy18():
    return hriprox.load_skeleton(str(MODELS / "human" / "gypsy18.yaml"))


def standing_operator(human):
    """The operator of tools/examples/pa10_human_scene.hpp: standing, arms down, 0.85 m in front
    of the PA-10, turned from gypsy18's Y-up frame into the Z-up world, facing the robot."""
    q = np.zeros(human.dof)
    q[human.find_coordinate("hips.py")] = 0.899
    q[human.find_coordinate("left_upper_arm.z")] = np.deg2rad(-90.0)
    q[human.find_coordinate("right_upper_arm.z")] = np.deg2rad(90.0)
    c, s = np.cos(np.deg2rad(90.0)), np.sin(np.deg2rad(90.0))
    base = np.array([[1, 0, 0, 0.0], [0, c, -s, 0.85], [0, s, c, 0.0], [0, 0, 0, 1]])
    return q, base


def pa10_scene(arm, human, backend="analytic"):
    """The scene of pa10_human_scene.hpp built through the Python API: returns (service, robot,
    start, goal, margin)."""
    q, base = standing_operator(human)
    tracker = hriprox.ActorTracker(human, period=0.01)
    tracker.push(0.00, q, base)
    tracker.push(0.01, q, base)
    service = hriprox.ProximityService(backend)
    robot = service.add_robot("pa10", arm, self_collision=True)
    allowed = service.colliding_link_pairs(robot, np.zeros(arm.dof))
    service.remove_object("pa10")
    robot = service.add_robot("pa10", arm, self_collision=True, allowed_pairs=allowed)
    service.add_human("operator", human)
    service.set_human("operator", tracker)
    d = np.deg2rad
    start = np.array([d(90), d(-60), 0, d(-30), 0, 0, 0])
    goal = np.array([d(-90), d(-60), 0, d(-30), 0, 0, 0])
    return service, robot, start, goal, 0.15


def random_configurations(skeleton, n, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(skeleton.lower, skeleton.upper, size=(n, skeleton.dof))
