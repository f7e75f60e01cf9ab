# The Mitsubishi PA-10 (7 DOF) of Corrales et al. as 8 nodes, base, S1, S2, S3, E1, E2, W1, W2,
# each owning one bone (capsule): 8 bones, fitted to the link meshes.
#
# Source: ../shared/data/pa10-choreonoid/PA10.body (Choreonoid, MIT; numbers identical in
# OpenHRP3's pa10.main.wrl), whose links BASE, J1 … J7 are the paper's base, S1 … W2. Frame:
# Z up, the base frame on the mounting plane. Offsets are the links' `translation`, axes their
# `jointAxis`, limits their `jointRange` (degrees). No link frame is rotated in PA10.body.
#
# Bones: fitted with `hriprox fit models/robots/pa10_bone_bound.yaml --meshes
# ../shared/data/pa10-derived/choreonoid_stl` (the Choreonoid STL meshes BASE.stl, J1.stl …
# J7.stl, the meshes of Table 1): each bone is the minimum-volume capsule of its link's mesh
# vertices with its axis free in the link frame (start/end in the node frame, rounded to 1e-5 m,
# radius recomputed and rounded up, so every vertex is inside: tests/volume/pa10_meshes_test.cpp;
# a capsule is convex, so it holds the whole mesh). W2 also holds the fingers HAND_L/HAND_R at
# both ends of their travel (±0.03 m). Each bone's comment gives its volume, the mesh's and its
# convex hull's. pa10_bone_bound.yaml has the same kinematics with bones from each origin to the
# next joint around PA10.body's Collision primitives (`hriprox volumes` sets the two side by side).
#
# Meshes (`mesh:`): the Choreonoid link meshes converted to STL, each in its link's frame, in
# ../shared/data/pa10-derived/choreonoid_stl; they are not in this repository, so tools take
# their directory with --meshes (the hriprox command defaults to that directory).
# See also ../shared/data/pa10-derived/pa10_kinematics.csv.
name: pa10
angle_unit: degree
nodes:
  - name: base
    joint: {type: fixed}   # BASE: jointType fixed
    bone:
      # fitted to BASE.stl: 13681 cm3 (mesh 8213 cm3, hull 8209 cm3): waste 5467 cm3
      start: [0, 0, 0.04262]
      end: [0, 0, 0.15739]
      radius: 0.12453
      mesh: BASE.stl
  - name: S1
    parent: base
    offset: [0, 0, 0.2]   # J1 translation
    joint: {type: revolute, axis: [0, 0, 1], lower: -177, upper: 177}   # J1 jointAxis, jointRange
    bone:
      # fitted to J1.stl: 14416 cm3 (mesh 2567 cm3, hull 6422 cm3): waste 11849 cm3
      start: [-0.02371, -0.00636, 0.0836]
      end: [0.01898, 0.00508, 0.08312]
      radius: 0.1407
      mesh: J1.stl
  - name: S2
    parent: S1
    offset: [0, 0, 0.115]   # J2 translation
    joint: {type: revolute, axis: [1, 0, 0], lower: -94, upper: 94}   # J2
    bone:
      # fitted to J2.stl: 9656 cm3 (mesh 3996 cm3, hull 5097 cm3): waste 5660 cm3
      start: [0, 0.00501, -0.00001]
      end: [0, 0, 0.20501]
      radius: 0.09605
      mesh: J2.stl
  - name: S3
    parent: S2
    offset: [0, 0, 0.28]   # J3 translation
    joint: {type: revolute, axis: [0, 0, 1], lower: -174, upper: 174}   # J3
    bone:
      # fitted to J3.stl: 8150 cm3 (mesh 2461 cm3, hull 4311 cm3): waste 5689 cm3
      start: [0, 0, 0.08001]
      end: [0, 0, 0.16]
      radius: 0.10771
      mesh: J3.stl
  - name: E1
    parent: S3
    offset: [0, 0, 0.17]   # J4 translation
    joint: {type: revolute, axis: [1, 0, 0], lower: -137, upper: 137}   # J4
    bone:
      # fitted to J4.stl: 4624 cm3 (mesh 1883 cm3, hull 2679 cm3): waste 2741 cm3
      start: [0, 0, 0]
      end: [0, 0, 0.2]
      radius: 0.07072
      mesh: J4.stl
  - name: E2
    parent: E1
    offset: [0, 0, 0.25]   # J5 translation
    joint: {type: revolute, axis: [0, 0, 1], lower: -255, upper: 255}   # J5
    bone:
      # fitted to J5.stl: 7201 cm3 (mesh 1785 cm3, hull 3766 cm3): waste 5416 cm3
      start: [0, 0, 0.04]
      end: [0, 0, 0.24]
      radius: 0.08545
      mesh: J5.stl
  - name: W1
    parent: E2
    offset: [-0.0025, 0, 0.25]   # J6 translation
    joint: {type: revolute, axis: [1, 0, 0], lower: -165, upper: 165}   # J6
    bone:
      # fitted to J6.stl: 2214 cm3 (mesh 816 cm3, hull 1243 cm3): waste 1398 cm3
      start: [0, 0, -0.10001]
      end: [0, 0, 0.0408]
      radius: 0.05701
      mesh: J6.stl
  - name: W2
    parent: W1
    offset: [0, 0, 0.08]   # J7 translation
    joint: {type: revolute, axis: [0, 0, 1], lower: -255, upper: 255}   # J7
    bone:
      # fitted to J7.stl; HAND_L.stl moving -0.03 … 0.03 m along (0, 1, 0); HAND_R.stl moving -0.03 … 0.03 m along (0, 1, 0): 1143 cm3 (hull 772 cm3)
      start: [0, 0, 0.01586]
      end: [0, 0, 0.15483]
      radius: 0.04304
      mesh: J7.stl
