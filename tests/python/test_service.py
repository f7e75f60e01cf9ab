"""ProximityService through Python against the C++ service on the scene of
tools/examples/pa10_human_scene.hpp (tests/python/reference.cpp), every backend."""

import math

import numpy as np
import pytest

import hriprox
from conftest import pa10_scene, random_configurations, run_reference, csv_rows


def reference(backend, q):
    lines = run_reference("scene", backend, stdin=csv_rows(q)).splitlines()
    rows = [line.split(",") for line in lines[:-1]]
    motion = lines[-1].split(",")
    assert motion[0] == "motion"
    return rows, motion


@pytest.mark.parametrize("backend", hriprox.backend_names())
def test_clearance_equals_the_cpp_service(pa10, gypsy18, backend):
    service, robot, start, goal, margin = pa10_scene(pa10, gypsy18, backend)
    n = 64 if backend.startswith("bullet") else 256
    q = random_configurations(pa10, n, 11)
    rows, motion = reference(backend, q)
    r = service.clearance(robot, q)
    assert len(rows) == n
    for i, row in enumerate(rows):
        assert float(row[0]) == r["distance"][i], i
        assert row[1] == r["robot_links"][r["link_a"][i]]
        assert row[2] + "/" + row[3] == r["other_links"][r["link_b"][i]]
        assert [float(v) for v in row[4:13]] == [*r["point_a"][i], *r["point_b"][i], *r["normal"][i]]
        assert float(row[13]) == r["self_distance"][i]
        assert bool(int(row[14])) == service.is_free(robot, q[i], margin)
    assert set(r["other_kinds"]) <= {"human", "robot", "obstacle"}
    # The distances-only batch (the C++ batch call) and is_free over the batch agree.
    np.testing.assert_array_equal(service.clearance(robot, q, details=False)["distance"], r["distance"])
    np.testing.assert_array_equal(service.is_free(robot, q, margin),
                                  [bool(int(row[14])) for row in rows])
    m = service.check_motion(robot, start, goal, margin)
    assert [int(m["free"]), float(motion[2]), m["queries"]] == [int(motion[1]), m["last_free_fraction"], int(motion[3])]


def test_clearance_results_and_max_distance(pa10, gypsy18):
    service, robot, start, goal, margin = pa10_scene(pa10, gypsy18)
    one = service.clearance(robot, start)
    assert one["distance"].shape == () and one["point_a"].shape == (3,)
    assert one["found"] and one["other_links"][one["link_b"]].startswith("operator/")
    assert one["distance"] == pytest.approx(np.linalg.norm(one["point_b"] - one["point_a"]), abs=1e-12)
    far = service.clearance(robot, np.array([start, goal]), max_distance=1e-3)
    assert not far["found"].any() and np.all(np.isinf(far["distance"])) and np.all(far["link_b"] == -1)
    assert np.isnan(far["point_a"]).all()
    assert service.check_motion(robot, start, goal, margin)["free"] is False
    assert service.within_limits(robot, start)
    assert not service.within_limits(robot, pa10.upper + 0.1)


def test_obstacles_robots_clone_and_scene_changes(pa10, gypsy18):
    service, robot, start, goal, margin = pa10_scene(pa10, gypsy18)
    q = random_configurations(pa10, 32, 12)
    before = service.clearance(robot, q)["distance"]
    copy = service.clone()
    copy.add_obstacle("post", hriprox.Capsule([0.5, 0, 0], [0.5, 0, 2], 0.05))
    assert copy.has_object("post") and not service.has_object("post")
    np.testing.assert_array_equal(service.clearance(robot, q)["distance"], before)
    after = copy.clearance(robot, q)
    assert np.all(after["distance"] <= before)
    hits = after["distance"] < before
    assert hits.any() and all(after["other_kinds"][k] == "obstacle" for k in after["link_b"][hits])
    # A second robot: its links are other links of the first robot's clearance.
    base = np.eye(4)
    base[:3, 3] = [0.0, -1.2, 0.0]
    other = copy.add_robot("pa10_b", pa10, base=base)
    assert copy.robot_id("pa10_b") == other
    copy.set_robot_state(other, np.zeros(7))
    r = copy.clearance(robot, q)
    assert any(name.startswith("pa10_b/") for name in r["other_links"])
    copy.remove_object("post")
    copy.remove_object("pa10_b")
    np.testing.assert_array_equal(copy.clearance(robot, q)["distance"], before)
    # Humans given as capsules directly.
    copy.add_human("visitor", ["body"])
    copy.set_human("visitor", np.array([[0.0, -0.6, 0.0]]), np.array([[0.0, -0.6, 1.8]]), 0.3)
    assert np.all(copy.clearance(robot, q)["distance"] <= before)


def test_service_errors(pa10, gypsy18):
    service, robot, start, goal, margin = pa10_scene(pa10, gypsy18)
    with pytest.raises(ValueError, match=r"Q: expected shape \(N, 7\) or \(7,\), got \(2, 6\)"):
        service.clearance(robot, np.zeros((2, 6)))
    bad = np.zeros((3, 7))
    bad[1, 2] = np.inf
    with pytest.raises(hriprox.InputError):
        service.clearance(robot, bad)
    with pytest.raises(hriprox.InputError) as e:
        service.robot_id("nobody")
    assert "nobody" in str(e.value)
    with pytest.raises(hriprox.InputError):
        service.add_obstacle("operator", hriprox.Capsule([0, 0, 0], [0, 0, 0], 0.1))  # names are unique
    with pytest.raises(hriprox.InputError, match="backend|one of"):
        hriprox.ProximityService("no_such_backend")
    alone = hriprox.ProximityService()
    assert alone.backend == "analytic"
    assert alone.accuracy == hriprox.backend_accuracy("analytic") == {"kind": "exact", "relative": 1e-14, "absolute": 0.0}
    r = alone.clearance(alone.add_robot("x", pa10), np.zeros(7))
    assert not r["found"] and math.isinf(r["distance"])  # nothing else in the scene
