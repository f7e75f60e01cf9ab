# The Mitsubishi PA-10 (7 DOF) of Corrales et al. as 8 nodes, base, S1, S2, S3, E1, E2, W1, W2,
# each owning one bone (capsule) from its origin to the next joint: 8 bones. pa10.yaml, the model
# the tools use, has the same kinematics with each bone fitted to its link mesh (`hriprox fit` of
# this file); this one is kept to set the two side by side (`hriprox volumes`).
#
# Source: ../shared/data/pa10-choreonoid/PA10.body (Choreonoid, MIT; numbers identical in
# OpenHRP3's pa10.main.wrl), whose links BASE, J1 … J7 are the paper's base, S1 … W2. Frame:
# Z up, the base frame on the mounting plane. Offsets are the links' `translation`, axes their
# `jointAxis`, limits their `jointRange` (degrees). No link frame is rotated in PA10.body.
#
# Surface radii: the radius of the smallest capsule on the bone's segment that holds all the
# link's `Collision` primitives (cylinders, capsules, boxes; shapes in the link frame), i.e. the
# largest distance of a primitive's surface from the segment, rounded up to 0.1 mm. The
# primitive that sets it is named per link. The gripper (HAND_L, HAND_R, prismatic ±0.03 m) is
# part of W2's bone. See also ../shared/data/pa10-derived/pa10_kinematics.csv.
#
# Meshes (`mesh:`): the Choreonoid link meshes converted to STL, each in its link's frame, in
# ../shared/data/pa10-derived/choreonoid_stl; they are not in this repository, so tools take
# their directory with --meshes (the hriprox command defaults to that directory).
name: pa10_bone_bound
angle_unit: degree
nodes:
  - name: base
    joint: {type: fixed}   # BASE: jointType fixed
    bone:
      to: S1
      radius: 0.115   # BASE Cylinder radius 0.115 height 0.2, on the bone axis
      mesh: BASE.stl
  - name: S1
    parent: base
    offset: [0, 0, 0.2]   # J1 translation
    joint: {type: revolute, axis: [0, 0, 1], lower: -177, upper: 177}   # J1 jointAxis, jointRange
    bone:
      to: S2
      # J1 Capsule radius 0.058 height 0.062 at [-0.09, 0, 0.09] (along Z): its upper sphere
      # centre (-0.09, 0, 0.121) is 0.0902 from the segment end, + 0.058 = 0.1482
      radius: 0.1482
      mesh: J1.stl
  - name: S2
    parent: S1
    offset: [0, 0, 0.115]   # J2 translation
    joint: {type: revolute, axis: [1, 0, 0], lower: -94, upper: 94}   # J2
    bone:
      to: S3
      # J2 Cylinder radius 0.06 height 0.15 along X at x = -0.002: rim at x = -0.077,
      # hypot(0.077, 0.06) = 0.09762
      radius: 0.0977
      mesh: J2.stl
  - name: S3
    parent: S2
    offset: [0, 0, 0.28]   # J3 translation
    joint: {type: revolute, axis: [0, 0, 1], lower: -174, upper: 174}   # J3
    bone:
      to: E1
      radius: 0.113   # J3 Capsules radius 0.058 at x = ±0.055 (inside z 0 … 0.17): 0.055 + 0.058
      mesh: J3.stl
  - name: E1
    parent: S3
    offset: [0, 0, 0.17]   # J4 translation
    joint: {type: revolute, axis: [1, 0, 0], lower: -137, upper: 137}   # J4
    bone:
      to: E2
      # J4 Cylinder radius 0.05 height 0.1 along X at the origin: hypot(0.05, 0.05) = 0.07071
      radius: 0.0708
      mesh: J4.stl
  - name: E2
    parent: E1
    offset: [0, 0, 0.25]   # J5 translation
    joint: {type: revolute, axis: [0, 0, 1], lower: -255, upper: 255}   # J5
    bone:
      to: W1
      # J5 Boxes 0.03 × 0.07 × 0.27 centred at (±0.065, 0, 0.14): outer corners 0.09304 away
      radius: 0.0931
      mesh: J5.stl
  - name: W1
    parent: E2
    offset: [-0.0025, 0, 0.25]   # J6 translation
    joint: {type: revolute, axis: [1, 0, 0], lower: -165, upper: 165}   # J6
    bone:
      to: W2
      # J6 Cylinder radius 0.035 height 0.05 at z = -0.12 lies behind the joint (down to
      # z = -0.145): hypot(0.145, 0.035) = 0.14916 from the bone start
      radius: 0.1492
      mesh: J6.stl
  - name: W2
    parent: W1
    offset: [0, 0, 0.08]   # J7 translation
    joint: {type: revolute, axis: [0, 0, 1], lower: -255, upper: 255}   # J7
    bone:
      # to the finger tips: HAND_L/HAND_R Box 0.03 × 0.01 × 0.07 centred at z = 0.125 reaches
      # z = 0.16
      end: [0, 0, 0.16]
      # fingers fully open (±0.03): box corners at |x| = 0.015, |y| = 0.04, hypot = 0.04272
      # (J7 Cylinder radius 0.04 is inside)
      radius: 0.0428
      mesh: J7.stl
