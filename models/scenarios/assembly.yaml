# The assembly task of Corrales et al. (§5, Figs. 5–7): two PA-10 arms and one human operator
# assemble a metallic structure over 100 s.
#
#  - robot1 takes a tube from a storage box (behind it, at its −x −y side) and inserts it
#    into a free connector of the structure (in front, towards +x +y). It is monitored
#    against the human and pauses while stopped (closed loop).
#  - robot2 holds another tube still for the whole task; as in the paper it is not monitored.
#  - The human prepares connectors outside the cell (phase 1, 0–35 s), walks in to screw the
#    first connector at the end of robot2's tube while robot1 approaches the structure and
#    has to stop (phase 2, 36–67 s), then walks around robot2 to the other end of the tube
#    and screws the second connector (phase 3, 68–100 s).
#
# The layout (robot1 at the origin, robot2 1.9 m along +x, structure between them at y ≈ 0.5)
# and the timing are ours: the paper gives the phases and the stop (53–67 s), not the
# geometry. The human's limbs are real motion capture (Boxing_Toes.bvh, the calmer parts:
# the boxer falls at 24–29 s and those seconds are not used), its hips' horizontal position
# and heading are pinned so the scripted path alone moves the body through the cell.
#
# World frame: Z up, metres. The human model is Y up (BVH style): its base rotation turns it
# upright (rpy 90° about X); then facing direction = Rz(yaw) · (0, −1, 0).
name: assembly
description: Paper §5 assembly task, two PA-10s and one human, 100 s
period: 0.05         # s (20 Hz; the paper's loop took 0.0625 s per frame)
duration: 100
angle_unit: degree
monitor:
  threshold: 0.5     # m, the paper's
  # The paper resumes as soon as the distance is above the threshold again. Taken literally
  # this makes the arm chatter: once stopped its radii shrink by |v|·Δt, the distance rises
  # above 0.5 m, it moves, grows and stops again (16 stops in 12 s here). A 0.1 m band and a
  # 1 s minimum stop keep it still while the operator works next to it.
  hysteresis: 0.1
  min_stop_time: 1.0
phases:
  - {name: "phase 1: human outside, robot1 fetches the tube", start: 0, end: 35}
  - {name: "phase 2: human screws connector 1, robot1 approaches", start: 36, end: 67}
  - {name: "phase 3: human screws connector 2, robot1 inserts", start: 68, end: 100}
actors:
  - name: robot1
    kind: robot
    model: ../robots/pa10.yaml
    # Joint encoders read through the controller: a little noise, so the adaptive-window
    # estimator has something to smooth (paper Fig. 4, ε = 0.0052 rad).
    noise: {angular: 0.05, seed: 11}
    tracker: {estimator: adaptive_window, epsilon: 0.0052, radius: paper}
    max_link_speed: 5
    motion:
      waypoints:
        start: {S1: 0, S2: 20, E1: 70, W1: 60}   # home, arm raised
        start_dwell: 3
        max_speed: {default: 30}                 # deg/s, a cautious cell setting
        max_acceleration: {default: 40}          # deg/s²
        points:
          - {label: over the storage box, q: {S1: -45, S2: 30, E1: 60, W1: 60}, duration: 6}
          - {label: down to the tube, q: {S2: 45, E1: 75}, duration: 4, dwell: 3}
          - {label: lift the tube, q: {S2: 30, E1: 60}, duration: 4}
          - {label: carry to the ready pose, q: {S1: 95, S2: 20, E1: 70}, duration: 12, dwell: 10}
          - {label: approach the structure, q: {S1: 126, S2: 45, E1: 55}, duration: 18}
          - {label: insert, q: {S2: 50, E1: 52}, duration: 3, dwell: 3}
          - {label: release and retreat, q: {S1: 95, S2: 20, E1: 70}, duration: 8}
  - name: robot2
    kind: robot
    model: ../robots/pa10.yaml
    base: {position: [1.9, 0, 0]}
    motion:
      waypoints:
        start: {S1: -130, S2: 30, E1: 55, W1: 70}   # holds its tube towards the structure
  - name: human
    kind: human
    model: ../human/gypsy18.yaml
    base: {rpy: [90, 0, 0]}
    max_link_speed: 15
    motion:
      bvh: data:bvh-assimp/Boxing_Toes.bvh
      mapping: ../bvh/boxing_toes.yaml
      fixed: {hips.px: 0, hips.pz: 0, hips.y: 0}
      clips:
        - {label: preparing connectors, from: 5.0, to: 13.0, length: 36}
        - {label: walking in, from: 0.0, to: 0.5, length: 5, blend: 1}
        - {label: screwing connector 1, from: 15.0, to: 16.0, length: 22.5, blend: 1}
        - {label: walking around, from: 0.0, to: 0.5, length: 6.5, blend: 1}
        - {label: screwing connector 2, from: 15.0, to: 16.0, length: 26, blend: 1}
    path:
      - {label: at the bench outside the cell, time: 0, position: [1.0, 3.0, 0], yaw: 180}
      - {time: 36, position: [1.0, 3.0, 0], yaw: 180}
      - {label: at connector 1, time: 42, position: [1.2, 1.15, 0], yaw: 0}
      - {time: 65.5, position: [1.2, 1.15, 0], yaw: 0}
      - {time: 68.5, position: [2.9, 1.2, 0], yaw: -90}
      - {time: 71, position: [2.9, -1.0, 0], yaw: -180}
      - {label: at connector 2, time: 73, position: [1.6, -1.1, 0], yaw: -180}
checks:
  - {robot: robot1, humans: [human]}
plots:
  robot_links: [robot1/E2, robot1/W1, robot1/W2]
  human_links: [human/left_foot, human/right_hand]
  rate_coordinate: robot1/S1
