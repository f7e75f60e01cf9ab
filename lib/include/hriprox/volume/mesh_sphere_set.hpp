// Sphere sets fitted to a link's real geometry: k spheres whose union contains the solid a
// closed triangle mesh bounds (so every triangle, not only the vertices), with a proven bound on
// how far the union reaches beyond the solid; and the split of a total sphere count over the
// links of a robot that keeps the largest such bound small.
#pragma once

#include <vector>

#include "hriprox/geometry.hpp"
#include "hriprox/volume/triangle_mesh.hpp"

namespace hriprox::volumes {

struct MeshSphereSet {
  std::vector<Sphere> spheres;  // mesh frame, metres
  // Bound on the distance from any point of the union to the solid: max_i (R_i − depth(c_i)),
  // depth the signed distance of centre c_i from the surface (> 0 inside). Proof: the ball of
  // radius depth(c_i) around c_i lies in the solid, so a point p with |p − c_i| <= R_i is
  // within R_i − depth(c_i) of it (for a centre outside, depth < 0 and the triangle inequality
  // gives the same). A sphere-set distance is therefore below the surface distance by at most
  // this excess (plus the other side's).
  double excess = 0.0;
};

// The excess bound above for given spheres (brute force over the triangles).
double sphereSetExcess(const std::vector<Sphere>& spheres, const TriangleMesh& mesh);

// k >= 1 spheres covering the solid of `mesh`: coverMeshWithSpheres (k slabs across a line,
// each bounded by the minimal enclosing sphere of its clipped triangles, which contains the
// solid's part in the slab) along each of the mesh's three principal axes; the set with the
// smallest excess is kept. Throws InputError for k < 1 or a bad mesh.
MeshSphereSet fitSpheresToMesh(const TriangleMesh& mesh, int k);

// Splits `total` spheres over the meshes (at least one each): starting from one sphere per
// mesh, each further sphere goes to the mesh whose current set has the largest excess. Returns
// the fitted sets in mesh order, each with exactly the spheres handed to it: where more slabs
// would not lower the excess (the slab fit is not monotone in k) or a slab is empty, the set
// repeats a sphere. Throws InputError when total < meshes.size().
std::vector<MeshSphereSet> splitSpheresOverMeshes(const std::vector<const TriangleMesh*>& meshes, int total);

}  // namespace hriprox::volumes
