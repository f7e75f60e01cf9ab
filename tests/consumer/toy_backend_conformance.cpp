// A backend written outside hriprox, against the installed package only: every enabled link
// pair through hriprox::core's capsule kernel, no pruning. It must pass the installed
// conformance suite (hriprox::testing) exactly as hriprox's own backends do.
#include <hriprox/pair_accumulator.hpp>
#include <hriprox/proximity_backend.hpp>
#include <hriprox/signed_distance.hpp>
#include <hriprox/testing/backend_conformance.hpp>

namespace toy {

class BruteForceBackend final : public hriprox::ProximityBackend {
 public:
  std::string_view name() const override { return "toy_brute_force"; }
  std::unique_ptr<hriprox::ProximityBackend> clone() const override {
    return std::make_unique<BruteForceBackend>(*this);
  }
  hriprox::Accuracy accuracy() const override { return hriprox::Accuracy::exact(1e-14); }

 protected:
  void computeDistance(hriprox::ActorId a, hriprox::ActorId b, const hriprox::DistanceRequest& request,
                       hriprox::DistanceResult& result) override {
    const Actor& first = actor(a);
    const Actor& second = actor(b);
    hriprox::PairAccumulator pairs(request, result, first.capsules.size());
    for (std::uint32_t i = 0; i < first.capsules.size(); ++i)
      for (std::uint32_t j = 0; j < second.capsules.size(); ++j) {
        if (!first.enabled[i] || !second.enabled[j]) continue;
        pairs.add(hriprox::pairDistance({a, i}, {b, j}, hriprox::signedDistance(first.capsules[i], second.capsules[j])));
        ++result.pair_tests;
      }
    pairs.finish();
  }
};

}  // namespace toy

HRIPROX_BACKEND_CONFORMANCE(Toy, hriprox::testing::BackendUnderTest{
                                     "brute_force", [] { return std::make_unique<toy::BruteForceBackend>(); },
                                     hriprox::Accuracy::exact(1e-14)});
