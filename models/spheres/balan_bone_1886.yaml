# Sphere-set model with the sphere counts of Balan and Bone, "Real-time 3D collision avoidance
# method for safe human and robot coexistence", IEEE/RSJ IROS 2006, 276-282 (reference [8] of
# Corrales et al.): 46 spheres on the human and 41 on the robot, 46 x 41 = 1886 sphere pair
# tests per frame. Only the totals are published; the split over the links and the spheres
# are ours.
#
# Made by `hriprox spheres --name balan_bone_1886 --robot-spheres 41 --human-spheres 46 --scenario models/scenarios/assembly.yaml --reference TEXT`; edit that, not this file.
#
# Robot (41 spheres; links of models/robots/pa10.yaml):
# - With its meshes (link_spheres, used by Bullet for a link that carries its mesh): spheres
#   fixed in the link frame whose union holds the link's mesh, every triangle: each triangle
#   is cut into pieces of edge <= 0.01 m and each piece lies wholly in one sphere (a ball
#   holds a triangle iff it holds its corners). The union also holds a grid of points inside
#   the solid (spacing g below), so a capsule of radius >= g·sqrt(3)/2 inside the solid meets
#   it. Centres: greedy set cover of the pieces and grid points by candidates (grid points and
#   vertices) at the smallest excess found by bisection, then a pattern search on each centre
#   (hriprox/volume/mesh_sphere_set.hpp); spheres go to the link with the largest excess.
#   Excess = max(R - depth of the centre): no point of the union is farther from the solid,
#   so the sphere-set distance is below the mesh distance by at most the robot link's excess
#   plus the human link's. Each frame Bullet adds the link's motion term |v|·Δt (capsule
#   radius minus surface radius) to every radius, so the set stays conservative for the
#   swept volume the capsule claims.
# - Without meshes (e.g. the demo): the counts under actors/robot cover each capsule as for
#   the human, split to minimise the largest covering excess at the model's bones.
#
# Human (46 spheres): the human model is capsules, so each link's capsule is covered by its
# count of equal spheres on the axis (hriprox/bullet/sphere_covering.hpp), recomputed every
# frame; the counts minimise the largest covering excess R - r at the lengths of
# the human 'human' of models/scenarios/assembly.yaml. The excess does not grow with the dynamic radius.
# Each link gives L, r and the excess at those lengths, and at the nominal lengths of
# models/human/gypsy18.yaml.
name: balan_bone_1886
actors:
  human:  # 46 spheres; largest excess 39.8 mm (replayed lengths), 47.2 mm (nominal)
    hips:            2   # L 0.307 m, r 0.1829 m: excess 35.0 mm; nominal L 0.162 m: 12.4 mm
    chest:           2   # L 0.224 m, r 0.1921 m: excess 20.7 mm; nominal L 0.376 m: 46.5 mm
    neck:            2   # L 0.110 m, r 0.0706 m: excess 12.0 mm; nominal L 0.187 m: 26.6 mm
    head:            2   # L 0.170 m, r 0.0957 m: excess 20.0 mm; nominal L 0.131 m: 13.3 mm
    left_collar:     2   # L 0.200 m, r 0.0666 m: excess 30.0 mm; nominal L 0.207 m: 31.6 mm
    left_upper_arm:  3   # L 0.256 m, r 0.0666 m: excess 19.3 mm; nominal L 0.335 m: 29.4 mm
    left_forearm:    2   # L 0.235 m, r 0.0554 m: excess 39.8 mm; nominal L 0.267 m: 47.2 mm
    left_hand:       2   # L 0.150 m, r 0.0480 m: excess 22.9 mm; nominal L 0.193 m: 32.2 mm
    right_collar:    2   # L 0.200 m, r 0.0666 m: excess 30.0 mm; nominal L 0.207 m: 31.6 mm
    right_upper_arm: 3   # L 0.256 m, r 0.0666 m: excess 19.3 mm; nominal L 0.335 m: 29.4 mm
    right_forearm:   2   # L 0.235 m, r 0.0554 m: excess 39.8 mm; nominal L 0.267 m: 47.2 mm
    right_hand:      2   # L 0.150 m, r 0.0480 m: excess 22.9 mm; nominal L 0.193 m: 32.2 mm
    left_thigh:      3   # L 0.422 m, r 0.1151 m: excess 31.0 mm; nominal L 0.412 m: 29.8 mm
    left_shin:       4   # L 0.434 m, r 0.0706 m: excess 24.8 mm; nominal L 0.414 m: 22.9 mm
    left_foot:       3   # L 0.258 m, r 0.0555 m: excess 21.7 mm; nominal L 0.216 m: 16.4 mm
    right_thigh:     3   # L 0.422 m, r 0.1151 m: excess 31.0 mm; nominal L 0.412 m: 29.8 mm
    right_shin:      4   # L 0.434 m, r 0.0706 m: excess 24.8 mm; nominal L 0.414 m: 22.9 mm
    right_foot:      3   # L 0.258 m, r 0.0555 m: excess 21.7 mm; nominal L 0.216 m: 16.4 mm
  robot:  # 41 spheres covering the capsules, largest excess 2.1 mm; with its meshes 41 on the meshes (link_spheres), largest excess 48.4 mm
    base:  4   # capsule L 0.115 m, r 0.1245 m: excess 1.4 mm; BASE.stl: 5 spheres, excess 45.4 mm (g 14.0 mm)
    S1:    2   # capsule L 0.044 m, r 0.1407 m: excess 1.5 mm; J1.stl: 11 spheres, excess 47.7 mm (g 14.2 mm)
    S2:    6   # capsule L 0.205 m, r 0.0960 m: excess 2.1 mm; J2.stl: 3 spheres, excess 38.3 mm (g 11.7 mm)
    S3:    3   # capsule L 0.080 m, r 0.1077 m: excess 1.7 mm; J3.stl: 6 spheres, excess 48.4 mm (g 11.0 mm)
    E1:    7   # capsule L 0.200 m, r 0.0707 m: excess 1.9 mm; J4.stl: 3 spheres, excess 26.4 mm (g 9.1 mm)
    E2:    7   # capsule L 0.200 m, r 0.0854 m: excess 1.6 mm; J5.stl: 9 spheres, excess 47.0 mm (g 11.0 mm)
    W1:    6   # capsule L 0.141 m, r 0.0570 m: excess 1.6 mm; J6.stl: 3 spheres, excess 23.4 mm (g 7.2 mm)
    W2:    6   # capsule L 0.139 m, r 0.0430 m: excess 2.1 mm; J7.stl: 1 sphere, excess 36.4 mm (g 5.5 mm)
# The bounds above in metres, for tests and tools: the mesh excess and grid spacing of each
# robot link, and the human's excess at the replayed lengths.
fit:
  robot:
    base: {mesh_excess: 0.0454261, grid_spacing: 0.0139894, piece_edge: 0.01}
    S1: {mesh_excess: 0.0476578, grid_spacing: 0.0141872, piece_edge: 0.01}
    S2: {mesh_excess: 0.0383148, grid_spacing: 0.0116808, piece_edge: 0.01}
    S3: {mesh_excess: 0.0483692, grid_spacing: 0.0109696, piece_edge: 0.01}
    E1: {mesh_excess: 0.0264179, grid_spacing: 0.0090856, piece_edge: 0.01}
    E2: {mesh_excess: 0.0469654, grid_spacing: 0.0110357, piece_edge: 0.01}
    W1: {mesh_excess: 0.0234108, grid_spacing: 0.0071958, piece_edge: 0.01}
    W2: {mesh_excess: 0.0363813, grid_spacing: 0.0055178, piece_edge: 0.01}
  human:
    hips: {length: 0.3068568, excess: 0.0349960}
    chest: {length: 0.2241738, excess: 0.0206509}
    neck: {length: 0.1100000, excess: 0.0120422}
    head: {length: 0.1700000, excess: 0.0199917}
    left_collar: {length: 0.2000000, excess: 0.0300120}
    left_upper_arm: {length: 0.2559027, excess: 0.0193355}
    left_forearm: {length: 0.2345179, excess: 0.0398174}
    left_hand: {length: 0.1500000, excess: 0.0228659}
    right_collar: {length: 0.2000000, excess: 0.0300120}
    right_upper_arm: {length: 0.2559027, excess: 0.0193355}
    right_forearm: {length: 0.2345179, excess: 0.0398174}
    right_hand: {length: 0.1500000, excess: 0.0228659}
    left_thigh: {length: 0.4222402, excess: 0.0310356}
    left_shin: {length: 0.4343028, excess: 0.0247752}
    left_foot: {length: 0.2583118, excess: 0.0217341}
    right_thigh: {length: 0.4222402, excess: 0.0310356}
    right_shin: {length: 0.4343028, excess: 0.0247752}
    right_foot: {length: 0.2583118, excess: 0.0217341}
# Robot spheres, link frame (the frame of the link's mesh), metres: [x, y, z, r].
link_spheres:
  base:
    - [0.000000000, 0.000000000, 0.100000001, 0.100948420]
    - [-0.013552278, 0.000000000, 0.100000001, 0.145348895]
    - [0.013552278, 0.000000000, 0.100000001, 0.145348895]
    - [0.000000000, -0.013552278, 0.100000001, 0.145348895]
    - [0.000000000, 0.013552278, 0.100000001, 0.145348895]
  S1:
    - [0.103903744, -0.000886698, 0.046631850, 0.075580142]
    - [-0.109790437, 0.000000000, 0.063035760, 0.072963087]
    - [-0.006933487, -0.085122993, 0.009833889, 0.053894312]
    - [-0.003386695, 0.076256015, 0.009833889, 0.054926830]
    - [-0.109790437, 0.000000000, 0.113134188, 0.070925508]
    - [0.104790442, 0.000000000, 0.109587397, 0.074159231]
    - [0.039174801, 0.052758522, 0.009833889, 0.056554118]
    - [0.039618150, -0.052758522, 0.009833889, 0.057491715]
    - [-0.056145217, -0.053201871, 0.009833889, 0.051727662]
    - [-0.057918613, 0.056748662, 0.009833889, 0.052840948]
    - [-0.023780746, -0.001773396, 0.009833889, 0.056394543]
  S2:
    - [0.000000000, 0.000309845, 0.117665541, 0.095732180]
    - [0.000000000, 0.005055179, 0.000127271, 0.096133276]
    - [0.000000000, -0.000055180, 0.222062886, 0.083446595]
  S3:
    - [-0.003085204, 0.008912811, 0.034926710, 0.081415246]
    - [0.075073289, 0.001028401, 0.151136048, 0.073295915]
    - [-0.075073289, 0.002399603, 0.152164450, 0.072738124]
    - [0.075073289, -0.002056802, 0.092517179, 0.073263134]
    - [-0.075073289, -0.002742403, 0.093545580, 0.071631950]
    - [-0.075073289, -0.002742403, 0.093545580, 0.071631950]
  E1:
    - [0.000000000, 0.000000000, 0.000058366, 0.074657710]
    - [0.000000000, 0.000000000, 0.196534532, 0.073202393]
    - [0.000000000, 0.000000000, 0.090346546, 0.056591938]
  E2:
    - [-0.009656234, 0.000000000, 0.035160883, 0.073013218]
    - [-0.064834717, 0.000000000, 0.181038997, 0.053299009]
    - [0.064834717, 0.000000000, 0.181038997, 0.056000863]
    - [-0.064834717, 0.000000000, 0.119997801, 0.054893727]
    - [0.064834717, 0.000000000, 0.114479952, 0.058782594]
    - [-0.064834717, 0.000000000, 0.234148287, 0.052450897]
    - [0.064834717, 0.000000000, 0.234148287, 0.052450422]
    - [-0.064834717, 0.000000000, 0.056197680, 0.054890175]
    - [0.015863814, 0.000000000, 0.040678732, 0.076101596]
  W1:
    - [0.000000000, 0.000000000, 0.000132544, 0.057090245]
    - [0.000000000, 0.000000000, -0.101508567, 0.056357243]
    - [-0.004947134, 0.000000000, 0.059947889, 0.048017026]
  W2:
    - [0.000000000, 0.000000000, 0.052329219, 0.073710491]
