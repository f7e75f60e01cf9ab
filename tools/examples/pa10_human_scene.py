"""The scene of pa10_human_scene.hpp through the Python module: the PA-10 at the origin with
self-collision on, and a standing operator (gypsy18.yaml) 0.85 m in front of it, fed through an
ActorTracker as the live monitor would. Used by clearance_map.py, bench/python_bench.py and the
Python tests, which check it answers exactly as the C++ scene does."""

from pathlib import Path

import numpy as np

import hriprox

MARGIN = 0.15  # m kept from the operator at every configuration


def standing_operator(human):
    """Coordinates and base (4x4) of the operator: standing, arms down, turned from gypsy18's
    Y-up frame into the Z-up world (+90 degrees about X), 0.85 m along +Y, facing the robot."""
    q = np.zeros(human.dof)
    q[human.find_coordinate("hips.py")] = 0.899  # hip joints' height (m), as in gypsy18.yaml
    q[human.find_coordinate("left_upper_arm.z")] = np.deg2rad(-90.0)  # from the T-pose down
    q[human.find_coordinate("right_upper_arm.z")] = np.deg2rad(90.0)
    c, s = np.cos(np.deg2rad(90.0)), np.sin(np.deg2rad(90.0))
    base = np.array([[1, 0, 0, 0.0], [0, c, -s, 0.85], [0, s, c, 0.0], [0, 0, 0, 1]])
    return q, base


def start_and_goal():
    """The arm reaching forward and down (S2 -60, E1 -30 degrees), swung from S1 +90 to -90."""
    d = np.deg2rad
    return np.array([d(90), d(-60), 0, d(-30), 0, 0, 0]), np.array([d(-90), d(-60), 0, d(-30), 0, 0, 0])


def make_scene(backend="analytic", models=None, arm=None, human=None):
    """Returns (service, robot id, arm skeleton, human skeleton)."""
    models = Path(models or hriprox.models_dir())
    arm = arm or hriprox.load_skeleton(str(models / "robots" / "pa10.yaml"))
    human = human or hriprox.load_skeleton(str(models / "human" / "gypsy18.yaml"))
    q, base = standing_operator(human)
    tracker = hriprox.ActorTracker(human, period=0.01)
    tracker.push(0.00, q, base)
    tracker.push(0.01, q, base)  # standing still: the dynamic radii are the surface radii
    service = hriprox.ProximityService(backend)
    robot = service.add_robot("pa10", arm, self_collision=True)
    # Links that overlap in the home pose touch by design: allow them, re-register the robot.
    allowed = service.colliding_link_pairs(robot, np.zeros(arm.dof))
    service.remove_object("pa10")
    robot = service.add_robot("pa10", arm, self_collision=True, allowed_pairs=allowed)
    service.add_human("operator", human)
    service.set_human("operator", tracker)
    return service, robot, arm, human
