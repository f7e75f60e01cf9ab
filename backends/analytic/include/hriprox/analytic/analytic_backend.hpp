// The analytic SSL backend: exact capsule–capsule signed distances. Minimum queries run a
// SIMD batch kernel over the enabled links (lower-bound pruning, last frame's closest pair
// first), then the exact scalar routine on the winning pair for witness points and normal.
#pragma once

#include <cstdint>
#include <vector>

#include "hriprox/analytic/simd_path.hpp"
#include "hriprox/proximity_backend.hpp"

namespace hriprox {
namespace analytic {
struct Kernels;  // batch_kernel.hpp (internal)
}  // namespace analytic

enum class AnalyticMode {
  Pruned,      // "analytic": batch kernel, bounds and temporal coherence skip hopeless pairs
  BruteForce,  // "analytic_bruteforce": batch kernel on every pair (same answers, bit for bit)
  Scalar,      // "analytic_scalar": hriprox::signedDistance on every pair, one at a time
};

class AnalyticBackend final : public ProximityBackend {
 public:
  // Uses the fastest instruction set of this CPU.
  explicit AnalyticBackend(AnalyticMode mode = AnalyticMode::Pruned);
  // Forces an instruction set (tests compare them); throws if this CPU cannot run it.
  AnalyticBackend(AnalyticMode mode, analytic::SimdPath path);
  ~AnalyticBackend() override;

  std::string_view name() const override;
  std::unique_ptr<ProximityBackend> clone() const override;
  // Exact: within 1e-14 of the scene scale in every mode (worst measured against the GMP
  // reference: 7e-16, degenerate classes included; the batch kernel equals the scalar routine
  // to 9e-16).
  Accuracy accuracy() const override { return Accuracy::exact(1e-14); }
  AnalyticMode mode() const { return mode_; }
  analytic::SimdPath simdPath() const;

 protected:
  void onActorAdded(ActorId id) override;
  void onActorRemoved(ActorId id) override;
  void onActorUpdated(ActorId id) override;
  void onLinkEnabledChanged(ActorId id, std::uint32_t link) override;
  void computeDistance(ActorId a, ActorId b, const DistanceRequest& request,
                       DistanceResult& result) override;

 private:
  struct ActorState;  // the actor's capsule set and coherence (analytic_backend.cpp)

  PairDistance exactPair(ActorId a, std::uint32_t i, ActorId b, std::uint32_t j) const;
  void rebuild(ActorId id);
  void scalarQuery(ActorId a, ActorId b, const DistanceRequest& request, DistanceResult& result);

  AnalyticMode mode_;
  const analytic::Kernels* kernels_;
  std::vector<ActorState> state_;  // by actor id
  // Per-query work space, sized to the largest actor when actors are added.
  std::vector<double> values_;
  std::vector<std::uint32_t> slots_;
};

}  // namespace hriprox
