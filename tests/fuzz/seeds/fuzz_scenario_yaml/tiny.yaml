name: tiny
description: every section of a scenario on the fuzz workspace's tiny files
period: 0.1
duration: 2
angle_unit: degree
monitor:
  threshold: 0.5
  hysteresis: 0.05
  min_stop_time: 0.2
  timeout: 0.15
  separation: {human_speed: 1.6, reaction_time: 0.1, stopping_time: 0.3, intrusion: 0.1, uncertainty: 0.02}
actors:
  - name: arm
    model: ../robots/tiny.yaml
    base: {position: [0, 0, 0], rpy: [0, 0, 90]}
    motion:
      waypoints:
        start: {link: 0}
        start_dwell: 0.1
        points:
          - {q: {link: 45}, duration: 0.5, dwell: 0.1, label: out}
          - {q: {link: -45}, duration: 0.5}
        max_speed: {default: 90, link: 60}
        max_acceleration: 500
    tracker: {estimator: adaptive_window, epsilon: 0.3, max_window: 16, radius: conservative, reaction_time: 0.1, max_acceleration: 50}
    limits: {link: [-170, 170]}
    noise: {angular: 0.1, linear: 0.001, seed: 3}
  - name: arm2
    model: ../robots/tiny.yaml
    motion: {csv: ../motion/tiny.csv, angle_unit: radian}
  - name: person
    kind: human
    model: ../human/tiny.yaml
    motion:
      bvh: ../motion/tiny.bvh
      scale: 0.01
      clips:
        - {from: 0, to: 0.4, length: 1, mode: loop, label: a}
        - {from: 0.1, to: 0.3, length: 1, blend: 0.2, mode: pingpong}
      fixed: {hips.px: 0}
    path:
      - {time: 0, position: [1, 0, 0], yaw: 0, label: start}
      - {time: 2, position: [0.5, 0, 0], yaw: 90}
    max_link_speed: 10
checks:
  - {robot: arm, humans: [person], pause_when_stopped: true}
  - {robot: arm2, humans: [person], pause_when_stopped: false}
phases:
  - {name: one, start: 0, end: 1}
plots:
  robot_links: [arm/link]
  human_links: [person/chest]
  rate_coordinate: arm/link
