// A proximity backend for fault tests: it forwards to a real backend and lets the test change
// or break each answer (no pair found, a NaN distance, an exception) and each update. Without
// a real backend (nullptr) every answer is "nothing found" until on_distance says otherwise.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hriprox/backends.hpp"
#include "hriprox/proximity_backend.hpp"

namespace hriprox::testing {

class ScriptedBackend : public ProximityBackend {
 public:
  explicit ScriptedBackend(std::unique_ptr<ProximityBackend> inner) : inner_(std::move(inner)) {}
  explicit ScriptedBackend(const std::string& inner = "analytic") : ScriptedBackend(makeBackend(inner)) {}

  // Called after the real query of actors (a, b): may edit the result or throw.
  std::function<void(ActorId a, ActorId b, DistanceResult& result)> on_distance;
  // Called before an actor's update reaches the real backend: may throw.
  std::function<void(ActorId actor)> on_update;

  std::string_view name() const override { return "scripted"; }
  // The real backend's contract; a scripted answer promises nothing, so without one: exact 0.
  Accuracy accuracy() const override { return inner_ ? inner_->accuracy() : Accuracy::exact(0.0); }
  std::unique_ptr<ProximityBackend> clone() const override {
    throw std::logic_error("ScriptedBackend is not cloneable");
  }

 protected:
  void onActorAdded(ActorId id) override {
    if (!inner_) return;
    const ActorId inner = inner_->addActor(actorName(id), actor(id).link_names);
    if (inner != id) throw std::logic_error("ScriptedBackend: actor ids out of step");
  }
  void onActorUpdated(ActorId id) override {
    if (on_update) on_update(id);
    if (inner_) inner_->updateActor(id, actor(id).capsules, actor(id).surface_radii);
  }
  void computeDistance(ActorId a, ActorId b, const DistanceRequest& request, DistanceResult& result) override {
    if (inner_) inner_->distance(a, b, request, result);
    if (on_distance) on_distance(a, b, result);
  }

 private:
  std::unique_ptr<ProximityBackend> inner_;
};

}  // namespace hriprox::testing
