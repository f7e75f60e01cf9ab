"""Batch calls release the GIL: while one thread is inside a long batch, another thread runs
whole queries of its own (on its own clone). Overlap of the two threads' time intervals is
asserted, not a speed: without the GIL released the second thread could not run at all while
the first is inside its call, so no query of it could start and end in the middle of it."""

import threading
import time

import numpy as np
import pytest

import hriprox
from conftest import pa10_scene, random_configurations


def long_and_short(first_call, second_call):
    """Runs first_call once in a thread and second_call repeatedly in this thread until the first
    is done; returns (first's interval, list of second's intervals, errors of second)."""
    interval = {}
    started = threading.Event()

    def first():
        started.set()
        interval["start"] = time.perf_counter()
        first_call()
        interval["end"] = time.perf_counter()

    worker = threading.Thread(target=first)
    worker.start()
    started.wait()
    calls, errors = [], []
    while worker.is_alive():
        t0 = time.perf_counter()
        try:
            second_call()
        except RuntimeError as e:
            errors.append((t0, time.perf_counter(), str(e)))
        else:
            calls.append((t0, time.perf_counter()))
    worker.join()
    return (interval["start"], interval["end"]), calls, errors


def inside_middle(outer, inner):
    """True when interval inner lies within the middle half of interval outer."""
    quarter = (outer[1] - outer[0]) / 4
    return outer[0] + quarter < inner[0] and inner[1] < outer[1] - quarter


def test_two_clones_make_progress_together(pa10, gypsy18):
    service, robot, *_ = pa10_scene(pa10, gypsy18)
    mine = service.clone()
    big = random_configurations(pa10, 60000, 21)  # a long batch (~0.1 s or more)
    small = big[:64]
    (outer, calls, errors) = long_and_short(lambda: service.clearance(robot, big),
                                            lambda: mine.clearance(robot, small, details=False))
    assert not errors
    assert any(inside_middle(outer, c) for c in calls), (outer, calls[:3])


def test_distance_and_kinematics_release_the_gil(pa10):
    rng = np.random.default_rng(22)
    a = rng.uniform(-1, 1, (200000, 3))
    (outer, calls, _) = long_and_short(lambda: hriprox.distance(a, a + 0.1, 0.05, a[::-1], a[::-1] + 0.2, 0.05),
                                       lambda: hriprox.distance(a[:8], a[:8], 0.1, a[8:16], a[8:16], 0.1))
    assert any(inside_middle(outer, c) for c in calls)
    q = random_configurations(pa10, 100000, 23)
    (outer, calls, _) = long_and_short(lambda: hriprox.forward_kinematics(pa10, q),
                                       lambda: hriprox.forward_kinematics(pa10, q[:4]))
    assert any(inside_middle(outer, c) for c in calls)


def test_one_service_from_two_threads_is_refused(pa10, gypsy18):
    service, robot, *_ = pa10_scene(pa10, gypsy18)
    big = random_configurations(pa10, 60000, 24)
    (outer, calls, errors) = long_and_short(lambda: service.clearance(robot, big),
                                            lambda: service.clearance(robot, big[:4]))
    # While the first thread is inside, the instance refuses a second caller (no data race).
    assert not any(inside_middle(outer, c) for c in calls)
    assert any(inside_middle(outer, e[:2]) for e in errors)
    assert "clone()" in errors[0][2]
    # Afterwards it answers again.
    assert np.isfinite(service.clearance(robot, big[:4])["distance"]).all()
