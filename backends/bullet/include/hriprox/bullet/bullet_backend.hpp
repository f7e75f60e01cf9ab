// The Bullet sphere-set backend: each capsule is covered by k spheres (btSphereShape objects in
// a btCollisionWorld with a btDbvtBroadphase), and the distance is the smallest sphere–sphere
// signed distance between the actors. Conservative: for capsules apart it is never larger than
// the capsule distance; for overlapping capsules it is an overlap (<= 0), though its depth is
// the deepest sphere pair's and may be shallower than the capsules'; and it is below the
// capsule distance by at most the two links' covering excess (coveringExcess()).
// A link that carries its mesh (setLinkMesh) and whose sphere-set model lists mesh-fitted
// spheres for it (link_spheres) uses those instead, as many as are listed, placed by the link
// pose and inflated by the link's motion term (capsule radius − surface radius): then the
// sphere distance is conservative against the mesh, below it by at most the model's stated
// excess. Giving or removing such a mesh rebuilds the actor's spheres (sphereCount changes).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "hriprox/bullet/sphere_set_model.hpp"
#include "hriprox/proximity_backend.hpp"

namespace hriprox {

struct BulletOptions {
  std::string name = "bullet";  // reported by name()
  int spheres_per_link = 4;     // k for links the model does not name (>= 1)
  std::optional<SphereSetModel> model;  // per-link counts (models/spheres/*.yaml), optional
};

// How Bullet is used, and why:
// - Links against the double-precision build; the constructor refuses a build whose headers
//   and library disagree on the precision (std::runtime_error).
// - Separate btSphereShape objects (a btMultiSphereShape is the convex hull of its spheres,
//   not their union; sphere margins are their radii, so no convex margin distorts anything).
// - Query: every sphere's broad-phase AABB is its exact box fattened by m/2 on each side, so
//   every sphere pair closer than m is an overlapping pair of the btDbvtBroadphase (deferred
//   pair search). The broad phase hands every overlapping pair to the overlap filter callback,
//   which keeps the pairs between the two actors in a reused list and admits none into the
//   pair cache (nothing is stored, hashed or revisited). Bullet's narrow phase then measures
//   each listed pair: btCollisionWorld::contactPairTest runs the dispatcher's sphere–sphere
//   algorithm in closest-point mode with the threshold m, so separated pairs are reported too
//   (the default contact thresholds, which would drop them, play no part). If the best found
//   lies beyond m (or none was found) m is raised (to the best found, or doubled) and the pass
//   repeated, so the answer is the true sphere-set minimum. m starts from the previous answer.
// - pair_tests counts the sphere pairs Bullet's narrow phase measured (all passes).
// - PairDistance: witness points on the two spheres, normal between their centres, s and t the
//   axis parameters of the two sphere centres on their capsules.
class BulletBackend final : public ProximityBackend {
 public:
  explicit BulletBackend(BulletOptions options = {});
  BulletBackend(const BulletBackend& other);
  BulletBackend& operator=(const BulletBackend&) = delete;
  ~BulletBackend() override;

  std::string_view name() const override { return options_.name; }
  std::unique_ptr<ProximityBackend> clone() const override;
  // Conservative, with each link's covering excess as its slack, within 1e-12 of the scene
  // scale (Bullet's sphere–sphere routine in double precision).
  Accuracy accuracy() const override { return Accuracy::conservative(1e-12); }
  double linkSlack(ActorId actor, std::uint32_t link) const override { return coveringExcess(actor, link); }
  std::size_t primitiveCount(ActorId actor) const override { return sphereCount(actor); }

  // Spheres covering each link of an actor (fixed at addActor).
  std::size_t sphereCount(ActorId actor) const;
  int sphereCount(ActorId actor, std::uint32_t link) const;
  // R − r of the link's covering for its current capsule, metres; +inf for a link on its
  // mesh-fitted spheres (they hold the mesh, not the capsule).
  double coveringExcess(ActorId actor, std::uint32_t link) const;

 protected:
  void onActorAdded(ActorId id) override;
  void onActorRemoved(ActorId id) override;
  void onActorUpdated(ActorId id) override;
  void onLinkMeshChanged(ActorId id, std::uint32_t link) override;
  void computeDistance(ActorId a, ActorId b, const DistanceRequest& request,
                       DistanceResult& result) override;

 private:
  struct Impl;
  BulletOptions options_;
  std::unique_ptr<Impl> impl_;
};

// The models/ directory: the source tree's (compile definition HRIPROX_MODELS_DIR) when it
// exists, else the installed share/hriprox/models (HRIPROX_INSTALLED_MODELS_DIR).
std::string defaultModelsDir();

// The registry's entry for "bullet", "bullet_2380" and "bullet_1886" (see backends.hpp):
// spheres_per_link 0 means 4; sphere_model (only for "bullet") is a model file, taken as
// given if it exists, else relative to models_dir; models_dir empty means defaultModelsDir().
// Throws InputError for a bad count, a missing or malformed model file.
std::unique_ptr<ProximityBackend> makeBulletBackend(std::string_view name, int spheres_per_link,
                                                    const std::string& sphere_model,
                                                    const std::string& models_dir);

}  // namespace hriprox
