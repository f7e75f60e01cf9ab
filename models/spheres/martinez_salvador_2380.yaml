# Sphere-set model with the sphere counts of Martinez-Salvador, Perez-Francisco and del Pobil,
# "Collision detection between robot arms and people", J. Intell. Robot. Syst. 38 (2003)
# 105-119 (reference [6] of Corrales et al.): 68 spheres on the human and 35 on the robot,
# 68 x 35 = 2380 sphere pair tests per frame. Only the totals are published; the split over
# the links and the spheres are ours.
#
# Made by `hriprox spheres --name martinez_salvador_2380 --robot-spheres 35 --human-spheres 68 --scenario models/scenarios/assembly.yaml --reference TEXT`; edit that, not this file.
#
# Robot (35 spheres; links of models/robots/pa10.yaml):
# - With its meshes (link_spheres, used by Bullet for a link that carries its mesh): spheres
#   fixed in the link frame whose union holds the link's mesh, every triangle: each triangle
#   is cut into pieces of edge <= 0.01 m and each piece lies wholly in one sphere (a ball
#   holds a triangle iff it holds its corners). The union also holds a grid of points inside
#   the solid (spacing g below), so a capsule of radius >= g·sqrt(3)/2 inside the solid meets
#   it. Centres: greedy set cover of the pieces and grid points by candidates (grid points and
#   vertices) at the smallest excess found by bisection, then a pattern search on each centre;
#   the set of k - 1 with its worst sphere split in two is tried too
#   (hriprox/volume/mesh_sphere_set.hpp); spheres go to the link with the largest excess.
#   Excess = max(R - depth of the centre): no point of the union is farther from the solid,
#   so the sphere-set distance is below the mesh distance by at most the robot link's excess
#   plus the human link's. Each frame Bullet adds the link's motion term |v|·Δt (capsule
#   radius minus surface radius) to every radius, so the set stays conservative for the
#   swept volume the capsule claims.
# - Without meshes (e.g. the demo): the counts under actors/robot cover each capsule as for
#   the human, split to minimise the largest covering excess at the model's bones.
#
# Human (68 spheres): the human model is capsules, so each link's capsule is covered by its
# count of equal spheres on the axis (hriprox/volume/sphere_covering.hpp), recomputed every
# frame; the counts minimise the largest covering excess R - r at the lengths of
# the human 'human' of models/scenarios/assembly.yaml. The excess does not grow with the dynamic radius.
# Each link gives L, r and the excess at those lengths, and at the nominal lengths of
# models/human/gypsy18.yaml.
name: martinez_salvador_2380
actors:
  human:  # 68 spheres; largest excess 16.1 mm (replayed lengths), 26.6 mm (nominal)
    hips:            3   # L 0.307 m, r 0.1829 m: excess 13.0 mm; nominal L 0.162 m: 4.0 mm
    chest:           3   # L 0.224 m, r 0.1921 m: excess 7.0 mm; nominal L 0.376 m: 18.0 mm
    neck:            2   # L 0.110 m, r 0.0706 m: excess 12.0 mm; nominal L 0.187 m: 26.6 mm
    head:            3   # L 0.170 m, r 0.0957 m: excess 7.5 mm; nominal L 0.131 m: 4.7 mm
    left_collar:     3   # L 0.200 m, r 0.0666 m: excess 13.0 mm; nominal L 0.207 m: 13.8 mm
    left_upper_arm:  4   # L 0.256 m, r 0.0666 m: excess 10.6 mm; nominal L 0.335 m: 16.8 mm
    left_forearm:    4   # L 0.235 m, r 0.0554 m: excess 10.5 mm; nominal L 0.267 m: 13.0 mm
    left_hand:       3   # L 0.150 m, r 0.0480 m: excess 10.0 mm; nominal L 0.193 m: 15.0 mm
    right_collar:    3   # L 0.200 m, r 0.0666 m: excess 13.0 mm; nominal L 0.207 m: 13.8 mm
    right_upper_arm: 4   # L 0.256 m, r 0.0666 m: excess 10.6 mm; nominal L 0.335 m: 16.8 mm
    right_forearm:   4   # L 0.235 m, r 0.0554 m: excess 10.5 mm; nominal L 0.267 m: 13.0 mm
    right_hand:      3   # L 0.150 m, r 0.0480 m: excess 10.0 mm; nominal L 0.193 m: 15.0 mm
    left_thigh:      5   # L 0.422 m, r 0.1151 m: excess 10.5 mm; nominal L 0.412 m: 10.0 mm
    left_shin:       6   # L 0.434 m, r 0.0706 m: excess 11.1 mm; nominal L 0.414 m: 10.2 mm
    left_foot:       4   # L 0.258 m, r 0.0555 m: excess 12.3 mm; nominal L 0.216 m: 9.1 mm
    right_thigh:     5   # L 0.422 m, r 0.1151 m: excess 10.5 mm; nominal L 0.412 m: 10.0 mm
    right_shin:      5   # L 0.434 m, r 0.0706 m: excess 16.1 mm; nominal L 0.414 m: 14.8 mm
    right_foot:      4   # L 0.258 m, r 0.0555 m: excess 12.3 mm; nominal L 0.216 m: 9.1 mm
  robot:  # 35 spheres covering the capsules, largest excess 3.2 mm; with its meshes 35 on the meshes (link_spheres), largest excess 53.9 mm
    base:  3   # capsule L 0.115 m, r 0.1245 m: excess 2.9 mm; BASE.stl: 1 sphere, excess 53.9 mm (g 14.0 mm)
    S1:    2   # capsule L 0.044 m, r 0.1407 m: excess 1.5 mm; J1.stl: 11 spheres, excess 47.7 mm (g 14.2 mm)
    S2:    5   # capsule L 0.205 m, r 0.0960 m: excess 3.2 mm; J2.stl: 3 spheres, excess 38.3 mm (g 11.7 mm)
    S3:    3   # capsule L 0.080 m, r 0.1077 m: excess 1.7 mm; J3.stl: 6 spheres, excess 46.9 mm (g 11.0 mm)
    E1:    6   # capsule L 0.200 m, r 0.0707 m: excess 2.6 mm; J4.stl: 3 spheres, excess 26.4 mm (g 9.1 mm)
    E2:    6   # capsule L 0.200 m, r 0.0854 m: excess 2.2 mm; J5.stl: 7 spheres, excess 49.0 mm (g 11.0 mm)
    W1:    5   # capsule L 0.141 m, r 0.0570 m: excess 2.5 mm; J6.stl: 3 spheres, excess 23.4 mm (g 7.2 mm)
    W2:    5   # capsule L 0.139 m, r 0.0430 m: excess 3.1 mm; J7.stl: 1 sphere, excess 36.4 mm (g 5.5 mm)
# The bounds above in metres, for tests and tools: the mesh excess and grid spacing of each
# robot link, and the human's excess at the replayed lengths.
fit:
  robot:
    base: {mesh_excess: 0.0539123, grid_spacing: 0.0139894, piece_edge: 0.01}
    S1: {mesh_excess: 0.0477127, grid_spacing: 0.0141872, piece_edge: 0.01}
    S2: {mesh_excess: 0.0383106, grid_spacing: 0.0116808, piece_edge: 0.01}
    S3: {mesh_excess: 0.0468844, grid_spacing: 0.0109696, piece_edge: 0.01}
    E1: {mesh_excess: 0.0264179, grid_spacing: 0.0090856, piece_edge: 0.01}
    E2: {mesh_excess: 0.0489778, grid_spacing: 0.0110357, piece_edge: 0.01}
    W1: {mesh_excess: 0.0234108, grid_spacing: 0.0071958, piece_edge: 0.01}
    W2: {mesh_excess: 0.0363813, grid_spacing: 0.0055178, piece_edge: 0.01}
  human:
    hips: {length: 0.3068568, excess: 0.0130122}
    chest: {length: 0.2241738, excess: 0.0070497}
    neck: {length: 0.1100000, excess: 0.0120422}
    head: {length: 0.1700000, excess: 0.0075400}
    left_collar: {length: 0.2000000, excess: 0.0129588}
    left_upper_arm: {length: 0.2559027, excess: 0.0106325}
    left_forearm: {length: 0.2345179, excess: 0.0104533}
    left_hand: {length: 0.1500000, excess: 0.0099747}
    right_collar: {length: 0.2000000, excess: 0.0129588}
    right_upper_arm: {length: 0.2559027, excess: 0.0106325}
    right_forearm: {length: 0.2345179, excess: 0.0104533}
    right_hand: {length: 0.1500000, excess: 0.0099747}
    left_thigh: {length: 0.4222402, excess: 0.0104572}
    left_shin: {length: 0.4343028, excess: 0.0111431}
    left_foot: {length: 0.2583118, excess: 0.0123041}
    right_thigh: {length: 0.4222402, excess: 0.0104572}
    right_shin: {length: 0.4343028, excess: 0.0160689}
    right_foot: {length: 0.2583118, excess: 0.0123041}
# Robot spheres, link frame (the frame of the link's mesh), metres: [x, y, z, r].
link_spheres:
  base:
    - [0.000000000, 0.000000000, 0.100000001, 0.153912333]
  S1:
    - [0.103460395, -0.000886698, 0.046631850, 0.075466156]
    - [-0.109790437, 0.000000000, 0.062149062, 0.073745180]
    - [-0.006046789, -0.082906249, 0.009833889, 0.053996164]
    - [-0.000726602, 0.079802806, 0.009833889, 0.053739680]
    - [-0.109790437, 0.000000000, 0.113134188, 0.072248996]
    - [0.104790442, 0.000000000, 0.109587397, 0.074159231]
    - [0.045381686, 0.052315173, 0.009833889, 0.054961654]
    - [0.037844754, -0.054088569, 0.009833889, 0.057546616]
    - [-0.067228940, -0.056748662, 0.009833889, 0.051105344]
    - [-0.058361962, 0.056748662, 0.009833889, 0.052768426]
    - [-0.021120652, -0.001773396, 0.009833889, 0.055325199]
  S2:
    - [0.000000001, 0.004871571, -0.000045057, 0.096130199]
    - [0.000071498, -0.000005445, 0.222226976, 0.083344512]
    - [-0.000107307, 0.000253035, 0.117697923, 0.095841489]
  S3:
    - [-0.015426018, 0.001028401, 0.040068716, 0.076416814]
    - [0.074794684, 0.000000376, 0.153297636, 0.071161660]
    - [-0.075037119, -0.000103984, 0.153479506, 0.071290822]
    - [0.015768819, -0.000000000, 0.040068716, 0.075582438]
    - [0.074970734, 0.000059935, 0.097653684, 0.071775294]
    - [-0.075076951, -0.000111864, 0.097767289, 0.071807426]
  E1:
    - [0.000000000, 0.000000000, 0.000058366, 0.074657710]
    - [0.000000000, 0.000000000, 0.196534532, 0.073202393]
    - [0.000000000, 0.000000000, 0.090346546, 0.056591938]
  E2:
    - [-0.064861351, -0.000080462, 0.057489205, 0.058307078]
    - [-0.064834717, -0.000000000, 0.135516749, 0.059150135]
    - [0.064878085, -0.002459470, 0.081541150, 0.057034096]
    - [-0.064834717, -0.000689731, 0.217939608, 0.063812517]
    - [0.064834717, -0.002414059, 0.224147187, 0.057839731]
    - [0.065116477, 0.002752633, 0.152718573, 0.058228840]
    - [0.010230558, 0.001026091, 0.035020501, 0.077901596]
  W1:
    - [0.000000000, 0.000000000, 0.000132544, 0.057090245]
    - [0.000000000, 0.000000000, -0.101508567, 0.056357243]
    - [-0.004947134, 0.000000000, 0.059947889, 0.048017026]
  W2:
    - [0.000000000, 0.000000000, 0.052329219, 0.073710491]
