// fcl_mesh against brute force over the triangles: distances and witness points of
// mesh–capsule and mesh–mesh pairs on small meshes and on the PA-10 link meshes at random
// poses, overlaps (crossing the surface, inside the solid), the motion term, every request
// type with max_distance (pruning must not change the answer), clones and bad input.
#include <gtest/gtest.h>

#include <random>

#include "hriprox/backends.hpp"
#include "hriprox/error.hpp"
#include "hriprox/io/mesh.hpp"
#include "hriprox/segment_distance.hpp"
#include "hriprox/signed_distance.hpp"
#include "hriprox/volume/pa10_links.hpp"
#include "hriprox/volume/triangle_distance.hpp"
#include "volume/mesh_builders.hpp"
#include "support/data_files.hpp"

namespace hriprox {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using volume::TriangleMesh;


Isometry3d randomPose(std::mt19937& rng, double spread) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  Isometry3d pose = Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Vector3d(n(rng), n(rng), n(rng)) * spread;
  return pose;
}

Capsule randomCapsule(std::mt19937& rng, double spread, double max_length, double max_radius) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vector3d c = Vector3d(n(rng), n(rng), n(rng)) * spread;
  const Vector3d d = Vector3d(n(rng), n(rng), n(rng)).normalized();
  const double len = u(rng) < 0.15 ? 0.0 : u(rng) * max_length;  // some spheres
  return Capsule{c - 0.5 * len * d, c + 0.5 * len * d, u(rng) * max_radius};
}

// The exact distance of the mesh (world pose) to the capsule, over every triangle.
volume::MeshClosest bruteForce(const TriangleMesh& mesh, const Isometry3d& pose, const Capsule& c) {
  const Isometry3d inv = pose.inverse();
  return volume::closestSegmentMesh(Segment{inv * c.a, inv * c.b}, mesh);
}

// Exact triangle–triangle distance over two meshes: for disjoint triangles the minimum is
// attained on an edge of one of them.
double bruteForce(const TriangleMesh& ma, const Isometry3d& pa, const TriangleMesh& mb, const Isometry3d& pb) {
  const Isometry3d ab = pa.inverse() * pb;
  TriangleMesh b_in_a = mb;
  for (Vector3d& v : b_in_a.vertices) v = ab * v;
  double best = INFINITY;
  using Pair = std::pair<const TriangleMesh*, const TriangleMesh*>;
  for (const auto& [from, to] : {Pair{&ma, &b_in_a}, Pair{&b_in_a, &ma}})
    for (const auto& t : from->triangles)
      for (int e = 0; e < 3; ++e) {
        const Segment edge{from->vertices[static_cast<std::size_t>(t[e])],
                           from->vertices[static_cast<std::size_t>(t[(e + 1) % 3])]};
        best = std::min(best, volume::closestSegmentMesh(edge, *to).closest.distance);
      }
  return best;
}

struct Scene {
  std::unique_ptr<ProximityBackend> backend = makeBackend("fcl_mesh");
  ActorId robot{}, human{};
};

// One meshed link against one capsule link.
Scene oneMeshOneCapsule(std::shared_ptr<const TriangleMesh> mesh) {
  Scene s;
  const std::vector<std::string> r{"link"}, h{"bone"};
  s.robot = s.backend->addActor("robot", r);
  s.human = s.backend->addActor("human", h);
  s.backend->setLinkMesh(s.robot, 0, std::move(mesh));
  return s;
}

// The robot link's capsule does not matter to fcl_mesh beyond its motion term (none here).
void place(Scene& s, const Isometry3d& pose, const Capsule& human, double motion = 0.0) {
  const Capsule link{pose.translation(), pose.translation(), 0.5 + motion};
  const double surface = 0.5;
  s.backend->updateActor(s.robot, std::span(&link, 1), std::span(&surface, 1), std::span(&pose, 1));
  s.backend->updateActor(s.human, std::span(&human, 1));
}

void checkPair(const PairDistance& p, const TriangleMesh& mesh, const Isometry3d& pose, const Capsule& c,
               double tol) {
  const volume::MeshClosest ref = bruteForce(mesh, pose, c);
  if (volume::insideMesh(pose.inverse() * c.a, mesh) && ref.closest.distance > 0.0) {
    EXPECT_NEAR(p.distance, -(ref.closest.distance + c.radius), 1e-12);  // inside the solid
    return;
  }
  const double truth = ref.closest.distance - c.radius;
  if (truth <= 0.0) return;  // overlaps are checked separately
  EXPECT_NEAR(p.distance, truth, tol);
  EXPECT_GE(p.distance, truth - 1e-12);  // GJK's answer is the distance of two real points
  // Witnesses: a on the mesh surface, b on the capsule surface, b − a = distance · normal.
  const Vector3d pa_local = pose.inverse() * p.point_a;
  EXPECT_LE(volume::closestPointMesh(pa_local, mesh).closest.distance, 1e-7);
  EXPECT_NEAR((p.point_b - c.segment().at(closestParameter(c.segment(), p.point_b))).norm(), c.radius, 1e-7);
  EXPECT_NEAR((p.point_b - p.point_a).norm(), p.distance, 1e-7);
  EXPECT_LE((p.point_b - p.point_a - p.distance * p.normal).norm(), 1e-7);
  EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
}

TEST(FclMeshBackend, IsRegistered) {
  const std::vector<std::string> names = backendNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "fcl_mesh"), names.end());
  EXPECT_EQ(makeBackend("fcl_mesh")->name(), "fcl_mesh");
}

TEST(FclMeshBackend, BoxAgainstCapsulesMatchesBruteForce) {
  auto mesh = std::make_shared<const TriangleMesh>(testing::box({-0.1, -0.2, -0.05}, {0.1, 0.2, 0.3}));
  Scene s = oneMeshOneCapsule(mesh);
  std::mt19937 rng(7);
  DistanceResult r;
  int separated = 0;
  for (int k = 0; k < 400; ++k) {
    const Isometry3d pose = randomPose(rng, 0.1);
    const Capsule c = randomCapsule(rng, 0.4, 0.5, 0.1);
    place(s, pose, c);
    s.backend->distance(s.robot, s.human, {}, r);
    ASSERT_TRUE(r.found);
    SCOPED_TRACE(k);
    checkPair(r.minimum, *mesh, pose, c, 1e-9);
    separated += bruteForce(*mesh, pose, c).closest.distance > c.radius;
  }
  EXPECT_GT(separated, 200);
}

TEST(FclMeshBackend, Pa10LinksAgainstCapsulesMatchBruteForce) {
  HRIPROX_DATA_OR_SKIP(stl, "pa10-derived/choreonoid_stl");
  std::mt19937 rng(11);
  DistanceResult r;
  for (const volume::Pa10Link& link : volume::kPa10Links) {
    SCOPED_TRACE(std::string(link.mesh));
    auto mesh = std::make_shared<const TriangleMesh>(io::readMesh(stl + "/" + std::string(link.mesh)));
    Scene s = oneMeshOneCapsule(mesh);
    for (int k = 0; k < 60; ++k) {
      const Isometry3d pose = randomPose(rng, 0.2);
      const Capsule c = randomCapsule(rng, 0.5, 0.45, 0.12);
      place(s, pose, c);
      s.backend->distance(s.robot, s.human, {}, r);
      ASSERT_TRUE(r.found);
      checkPair(r.minimum, *mesh, pose, c, 1e-9);
    }
  }
}

TEST(FclMeshBackend, OverlapsAreNegativeEvenInsideTheSolid) {
  auto mesh = std::make_shared<const TriangleMesh>(testing::box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}));
  Scene s = oneMeshOneCapsule(mesh);
  DistanceResult r;
  const Isometry3d pose = Isometry3d::Identity();
  // Crossing the face x = 0.5: the core crosses the surface, distance −r.
  place(s, pose, Capsule{{0.3, 0, 0}, {0.8, 0, 0}, 0.05});
  s.backend->distance(s.robot, s.human, {}, r);
  EXPECT_NEAR(r.minimum.distance, -0.05, 1e-12);
  // Core outside, sphere reaching in by 0.02: e − r.
  place(s, pose, Capsule{{0.53, 0.1, 0}, {0.53, -0.1, 0}, 0.05});
  s.backend->distance(s.robot, s.human, {}, r);
  EXPECT_NEAR(r.minimum.distance, -0.02, 1e-12);
  EXPECT_LE((r.minimum.point_b - r.minimum.point_a - r.minimum.distance * r.minimum.normal).norm(), 1e-12);
  // Wholly inside, touching no triangle: FCL alone would say +0.25; the solid says −(e + r).
  place(s, pose, Capsule{{0, 0, -0.1}, {0, 0, 0.1}, 0.05});
  s.backend->distance(s.robot, s.human, {}, r);
  EXPECT_NEAR(r.minimum.distance, -(0.4 + 0.05), 1e-12);
  // Just outside again: exact and positive.
  place(s, pose, Capsule{{0.6, 0, -0.1}, {0.6, 0, 0.1}, 0.05});
  s.backend->distance(s.robot, s.human, {}, r);
  EXPECT_NEAR(r.minimum.distance, 0.05, 1e-9);
}

TEST(FclMeshBackend, MotionTermInflatesTheMesh) {
  auto mesh = std::make_shared<const TriangleMesh>(testing::icosphere(2, 0.1));
  Scene s = oneMeshOneCapsule(mesh);
  DistanceResult r;
  const Isometry3d pose = Isometry3d::Identity();
  const Capsule human{{0.5, 0, -0.2}, {0.5, 0, 0.2}, 0.07};
  place(s, pose, human, 0.03);
  s.backend->distance(s.robot, s.human, {}, r);
  const double bare = bruteForce(*mesh, pose, human).closest.distance - 0.07;
  EXPECT_NEAR(r.minimum.distance, bare - 0.03, 1e-9);
  EXPECT_NEAR(r.minimum.surface_distance, bare, 1e-9);
  EXPECT_NEAR(r.minimum.point_a.norm(), 0.1 + 0.03, 1e-6);  // on the inflated mesh (a vertex at x)
}

TEST(FclMeshBackend, MeshPairsMatchBruteForce) {
  HRIPROX_DATA_OR_SKIP(stl, "pa10-derived/choreonoid_stl");
  auto a = std::make_shared<const TriangleMesh>(io::readMesh(stl + "/J6.stl"));
  auto b = std::make_shared<const TriangleMesh>(io::readMesh(stl + "/J7.stl"));
  auto backend = makeBackend("fcl_mesh");
  const std::vector<std::string> one{"l"};
  const ActorId x = backend->addActor("x", one), y = backend->addActor("y", one);
  backend->setLinkMesh(x, 0, a);
  backend->setLinkMesh(y, 0, b);
  std::mt19937 rng(5);
  DistanceResult r;
  int checked = 0;
  for (int k = 0; k < 12; ++k) {
    const Isometry3d pa = randomPose(rng, 0.05), pb = randomPose(rng, 0.3);
    const Capsule ca{pa.translation(), pa.translation(), 1.0}, cb{pb.translation(), pb.translation(), 1.0};
    backend->updateActor(x, std::span(&ca, 1), {}, std::span(&pa, 1));
    backend->updateActor(y, std::span(&cb, 1), {}, std::span(&pb, 1));
    backend->distance(x, y, {}, r);
    const double truth = bruteForce(*a, pa, *b, pb);
    if (truth <= 0.0) continue;
    ++checked;
    EXPECT_NEAR(r.minimum.distance, truth, 1e-9);
    EXPECT_NEAR((r.minimum.point_b - r.minimum.point_a).norm(), truth, 1e-9);
  }
  EXPECT_GT(checked, 6);
}

// A robot of meshed PA-10 links and a human of capsules: every request type and max_distance
// give what testing every pair by brute force gives.
TEST(FclMeshBackend, EveryRequestTypeEqualsAllPairsByBruteForce) {
  HRIPROX_DATA_OR_SKIP(stl, "pa10-derived/choreonoid_stl");
  std::vector<std::string> links;
  std::vector<std::shared_ptr<const TriangleMesh>> meshes;
  for (const volume::Pa10Link& l : volume::kPa10Links) {
    links.emplace_back(l.bone);
    meshes.push_back(std::make_shared<const TriangleMesh>(io::readMesh(stl + "/" + std::string(l.mesh))));
  }
  std::vector<std::string> bones;
  for (int i = 0; i < 6; ++i) bones.push_back("b" + std::to_string(i));
  auto backend = makeBackend("fcl_mesh");
  const ActorId robot = backend->addActor("robot", links);
  const ActorId human = backend->addActor("human", bones);
  for (std::uint32_t i = 0; i < links.size(); ++i) {
    if (i == 3) continue;  // one link stays a capsule
    backend->setLinkMesh(robot, i, meshes[i]);
  }
  std::mt19937 rng(3);
  DistanceResult r;
  for (int k = 0; k < 8; ++k) {
    std::vector<Isometry3d> poses;
    std::vector<Capsule> caps;
    for (std::size_t i = 0; i < links.size(); ++i) {
      Isometry3d p = randomPose(rng, 0.4);
      poses.push_back(p);
      caps.push_back(Capsule{p.translation(), p.translation() + Vector3d(0, 0, 0.1), 0.2});
    }
    std::vector<Capsule> human_caps;
    for (std::size_t j = 0; j < bones.size(); ++j) human_caps.push_back(randomCapsule(rng, 0.8, 0.4, 0.08));
    backend->updateActor(robot, caps, {}, poses);
    backend->updateActor(human, human_caps);
    // Brute force over all pairs.
    std::vector<std::vector<double>> d(links.size(), std::vector<double>(bones.size()));
    double best = INFINITY;
    for (std::size_t i = 0; i < links.size(); ++i)
      for (std::size_t j = 0; j < bones.size(); ++j) {
        d[i][j] = i == 3 ? signedDistance(caps[i], human_caps[j]).distance
                         : bruteForce(*meshes[i], poses[i], human_caps[j]).closest.distance - human_caps[j].radius;
        best = std::min(best, d[i][j]);
      }
    if (best <= 0.0) continue;
    SCOPED_TRACE(k);
    backend->distance(robot, human, {}, r);
    EXPECT_NEAR(r.minimum.distance, best, 1e-9);
    EXPECT_LT(r.pair_tests, links.size() * bones.size());  // the bounds pruned some
    const double cut = best + 0.1;
    backend->distance(robot, human, {QueryType::PerPair, cut}, r);
    std::size_t within = 0;
    for (std::size_t i = 0; i < links.size(); ++i)
      for (std::size_t j = 0; j < bones.size(); ++j) within += d[i][j] <= cut;
    EXPECT_EQ(r.pairs.size(), within);
    for (const PairDistance& p : r.pairs) EXPECT_NEAR(p.distance, d[p.a.link][p.b.link], 1e-9);
    backend->distance(robot, human, {QueryType::PerLink, INFINITY}, r);
    ASSERT_EQ(r.pairs.size(), links.size());
    for (const PairDistance& p : r.pairs)
      EXPECT_NEAR(p.distance, *std::min_element(d[p.a.link].begin(), d[p.a.link].end()), 1e-9);
    // The clone answers the same.
    auto copy = backend->clone();
    DistanceResult rc;
    copy->distance(robot, human, {}, rc);
    EXPECT_NEAR(rc.minimum.distance, best, 1e-9);
    // A disabled link takes part in no query.
    backend->distance(robot, human, {}, r);
    const std::uint32_t closest = r.minimum.a.link;
    backend->setLinkEnabled(robot, closest, false);
    double next = INFINITY;
    for (std::size_t i = 0; i < links.size(); ++i)
      if (i != closest) next = std::min(next, *std::min_element(d[i].begin(), d[i].end()));
    backend->distance(robot, human, {}, r);
    EXPECT_NEAR(r.minimum.distance, next, 1e-9);
    backend->setLinkEnabled(robot, closest, true);
  }
}

TEST(FclMeshBackend, BadInput) {
  auto backend = makeBackend("fcl_mesh");
  const std::vector<std::string> one{"l"};
  const ActorId x = backend->addActor("x", one);
  TriangleMesh broken = testing::box({0, 0, 0}, {1, 1, 1});
  broken.triangles[0][1] = 99;
  EXPECT_THROW(backend->setLinkMesh(x, 0, std::make_shared<const TriangleMesh>(broken)), InputError);
  EXPECT_THROW(backend->setLinkMesh(x, 4, nullptr), InputError);
  backend->setLinkMesh(x, 0, std::make_shared<const TriangleMesh>(testing::box({0, 0, 0}, {1, 1, 1})));
  EXPECT_TRUE(backend->hasLinkMeshes(x));
  const Capsule c{};
  EXPECT_THROW(backend->updateActor(x, std::span(&c, 1)), InputError);  // poses are required
  Isometry3d bad = Isometry3d::Identity();
  bad.linear() *= 2.0;
  EXPECT_THROW(backend->updateActor(x, std::span(&c, 1), {}, std::span(&bad, 1)), InputError);
  bad = Isometry3d::Identity();
  bad.translation().x() = std::nan("");
  EXPECT_THROW(backend->updateActor(x, std::span(&c, 1), {}, std::span(&bad, 1)), InputError);
  backend->setLinkMesh(x, 0, nullptr);
  EXPECT_FALSE(backend->hasLinkMeshes(x));
  EXPECT_NO_THROW(backend->updateActor(x, std::span(&c, 1)));
  // Backends that do not use meshes accept and ignore them.
  auto analytic = makeBackend("analytic");
  const ActorId y = analytic->addActor("y", one);
  analytic->setLinkMesh(y, 0, std::make_shared<const TriangleMesh>(testing::box({0, 0, 0}, {1, 1, 1})));
  const Isometry3d id = Isometry3d::Identity();
  EXPECT_NO_THROW(analytic->updateActor(y, std::span(&c, 1), {}, std::span(&id, 1)));
}

}  // namespace
}  // namespace hriprox
