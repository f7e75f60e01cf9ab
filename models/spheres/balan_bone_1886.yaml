# Sphere-set model with the sphere counts of Balan and Bone, "Real-time 3D collision avoidance
# method for safe human and robot coexistence", IEEE/RSJ IROS 2006, 276-282 (reference [8] of
# Corrales et al.): 46 spheres on the human and 41 on the robot, 46 x 41 = 1886 sphere pair
# tests per frame.
#
# Only the totals are published; the split over the links is ours. Each actor's spheres were
# handed out one at a time to the link with the largest covering excess (below), at the
# nominal link lengths and surface radii of models/human/gypsy18.yaml and
# models/robots/pa10_bone_bound.yaml (the robot's values below), then made left/right
# symmetric; so the counts minimise the largest excess of each actor on those bones. On the
# mesh-fitted bones of models/robots/pa10.yaml the same robot counts give a largest nominal
# excess of 8.0 mm.
#
# Placement (the same for every link, recomputed every frame from the link's capsule with its
# dynamic radius r and core length L; hriprox/bullet/sphere_covering.hpp): k spheres of one
# radius R with centres on the capsule axis, the two end spheres inset by u = R - r so they
# still hold the end caps, the others evenly spaced between them; R is the smallest radius for
# which the union contains the capsule: 2u + 2(k - 1)·sqrt(u² + 2ru) = L.
#
# Covering excess u = R - r: the sphere-set distance of a link pair is never larger than the
# capsule distance of separated capsules, an overlap for overlapping ones, and smaller than
# the capsule distance by at most u_a + u_b. The excess never grows with the dynamic radius,
# so the nominal values below (surface radii) bound it for any motion.
#
# Links are matched by name; see hriprox/bullet/sphere_set_model.hpp for actors with other
# link names.
name: balan_bone_1886
actors:
  human:  # 46 spheres; largest nominal excess 39.1 mm
    hips:            2   # L 0.162 m, r 0.1829 m: excess 12.4 mm
    chest:           3   # L 0.376 m, r 0.1921 m: excess 18.0 mm
    neck:            3   # L 0.187 m, r 0.0706 m: excess 11.1 mm
    head:            2   # L 0.131 m, r 0.0957 m: excess 13.3 mm
    left_collar:     2   # L 0.207 m, r 0.0666 m: excess 31.6 mm
    left_upper_arm:  3   # L 0.335 m, r 0.0666 m: excess 29.4 mm
    left_forearm:    3   # L 0.267 m, r 0.0554 m: excess 22.9 mm
    left_hand:       2   # L 0.193 m, r 0.0480 m: excess 32.2 mm
    right_collar:    2   # L 0.207 m, r 0.0666 m: excess 31.6 mm
    right_upper_arm: 3   # L 0.335 m, r 0.0666 m: excess 29.4 mm
    right_forearm:   3   # L 0.267 m, r 0.0554 m: excess 22.9 mm
    right_hand:      2   # L 0.193 m, r 0.0480 m: excess 32.2 mm
    left_thigh:      3   # L 0.412 m, r 0.1151 m: excess 29.8 mm
    left_shin:       3   # L 0.414 m, r 0.0706 m: excess 39.1 mm
    left_foot:       2   # L 0.216 m, r 0.0555 m: excess 35.7 mm
    right_thigh:     3   # L 0.412 m, r 0.1151 m: excess 29.8 mm
    right_shin:      3   # L 0.414 m, r 0.0706 m: excess 39.1 mm
    right_foot:      2   # L 0.216 m, r 0.0555 m: excess 35.7 mm
  robot:  # 41 spheres; largest nominal excess 3.2 mm
    base:            5   # L 0.200 m, r 0.1150 m: excess 2.6 mm
    S1:              3   # L 0.115 m, r 0.1482 m: excess 2.5 mm
    S2:              7   # L 0.280 m, r 0.0977 m: excess 2.6 mm
    S3:              4   # L 0.170 m, r 0.1130 m: excess 3.2 mm
    E1:              7   # L 0.250 m, r 0.0708 m: excess 2.9 mm
    E2:              6   # L 0.250 m, r 0.0931 m: excess 3.1 mm
    W1:              3   # L 0.080 m, r 0.1492 m: excess 1.3 mm
    W2:              6   # L 0.160 m, r 0.0428 m: excess 2.7 mm
