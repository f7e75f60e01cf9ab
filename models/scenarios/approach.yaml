# Speed and separation at work: a PA-10 sweeps its arm back and forth over a bench (its first
# joint between −30° and 120°, at up to 90°/s) while an operator walks up to the bench, works
# there and walks away. The arm's sweep carries it towards the operator and away again, so
# its speed towards the human changes sign twice per cycle. 16 s at 20 Hz.
#
# World frame: Z up, robot base at the origin. The human model's frame is Y up (BVH style),
# so its base turns it upright (rpy 90° about X); its path moves it in the world.
name: approach
description: A PA-10 sweeping over a bench while an operator walks up, works and leaves
period: 0.05
duration: 16
angle_unit: degree
monitor:
  threshold: 0.5
  hysteresis: 0.05
  separation: {human_speed: 1.6, reaction_time: 0.1, stopping_time: 0.3}
actors:
  - name: robot
    kind: robot
    model: ../robots/pa10.yaml
    noise: {angular: 0.02, seed: 5}
    motion:
      waypoints:
        start: {S1: 90, S2: 0, E1: 90, W1: 30}
        start_dwell: 0.5
        max_speed: {default: 90}
        max_acceleration: {default: 180}
        points:
          - {label: reach out, q: {S2: 60, E1: 20}, duration: 1.5}
          - {label: back, q: {S2: 0, E1: 90}, duration: 1.5}
          - {q: {S2: 60, E1: 20}, duration: 1.5}
          - {q: {S2: 0, E1: 90}, duration: 1.5}
          - {q: {S2: 60, E1: 20}, duration: 1.5}
          - {q: {S2: 0, E1: 90}, duration: 1.5}
          - {q: {S2: 60, E1: 20}, duration: 1.5}
          - {q: {S2: 0, E1: 90}, duration: 1.5}
          - {q: {S2: 60, E1: 20}, duration: 1.5}
          - {q: {S2: 0, E1: 90}, duration: 1.5}
  - name: human
    kind: human
    model: ../human/gypsy18.yaml
    base: {rpy: [90, 0, 0]}
    motion:
      waypoints:
        start: {hips.py: 0.93}
    path:
      - {time: 0, position: [-2.5, 2.2, 0], yaw: 90}
      - {time: 4, position: [-0.3, 1.3, 0], yaw: 90}
      - {time: 10, position: [-0.3, 1.3, 0], yaw: 90}
      - {time: 14, position: [2.5, 2.2, 0], yaw: 90}
checks:
  - {robot: robot, humans: [human]}
plots:
  robot_links: [robot/E2, robot/W1, robot/W2]
  human_links: [human/left_foot, human/right_hand]
  rate_coordinate: robot/S1
