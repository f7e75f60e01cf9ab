// The cheapest scenario the replay runs: every actor is one prismatic joint (limits ±1 m)
// with one bone, standing 3 m from the previous one, no motion (q = 0) and finite-difference
// rates, so a test can predict a link's speed exactly (|Δq| / Δt). For the reference model of
// the monitor's rule and the soak run.
#pragma once

#include <memory>
#include <string>

#include "hriprox/scenario/scenario.hpp"

namespace hriprox::testing {

inline std::shared_ptr<const Skeleton> sliderSkeleton() {
  static const std::shared_ptr<const Skeleton> skeleton = [] {
    auto s = std::make_shared<Skeleton>();
    s->name = "slider";
    Node n;
    n.name = "carriage";
    n.joint = Joint{JointType::Prismatic, Eigen::Vector3d::UnitZ(), EulerOrder::ZXY};
    s->addNode(n);
    Bone b;
    b.name = "carriage";
    b.end = Eigen::Vector3d(0.1, 0, 0);
    b.surface_radius = 0.05;
    s->addBone(b);
    s->coordinates()[0].lower = -1.0;
    s->coordinates()[0].upper = 1.0;
    return std::shared_ptr<const Skeleton>(std::move(s));
  }();
  return skeleton;
}

// A robot (actor 0) and `humans` humans (actors 1…), one check of the robot against all.
inline std::shared_ptr<scenario::Scenario> sliderScenario(std::size_t humans, std::size_t frames, double period,
                                                          const MonitorOptions& monitor, double max_link_speed) {
  auto sc = std::make_shared<scenario::Scenario>();
  sc->name = "sliders";
  sc->period = period;
  sc->duration = static_cast<double>(frames - 1) * period;
  for (std::size_t a = 0; a <= humans; ++a) {
    scenario::ActorSpec spec;
    spec.name = a == 0 ? "robot" : "human" + std::to_string(a);
    spec.kind = a == 0 ? scenario::ActorKind::Robot : scenario::ActorKind::Human;
    spec.skeleton = sliderSkeleton();
    spec.base = Eigen::Translation3d(0.0, 3.0 * static_cast<double>(a), 0.0) * Eigen::Isometry3d::Identity();
    spec.tracker.estimator = RateEstimator::FiniteDifference;
    spec.tracker.max_link_speed = max_link_speed;
    sc->actors.push_back(spec);
  }
  scenario::Check c;
  c.robot = 0;
  for (std::size_t h = 1; h <= humans; ++h) c.humans.push_back(h);
  sc->checks.push_back(c);
  sc->monitor = monitor;
  return sc;
}

}  // namespace hriprox::testing
