// Missed contacts on the assembly task: instants of the 100 fps truth at which the real
// human–robot surface distance is below the 0.5 m threshold while the monitor, sampling at the
// scenario's 50 ms, says RUN — per radius model, with the stop time each costs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "hriprox/backends.hpp"
#include "hriprox/error.hpp"
#include "hriprox/io/motion_limits.hpp"
#include "hriprox/io/scenario.hpp"
#include "hriprox/scenario/missed_contacts.hpp"
#include "support/boxing_capture.hpp"

namespace {

using namespace hriprox;

scenario::MissedContacts run(const scenario::Scenario& sc, RadiusModel model, double period) {
  scenario::MissedContactOptions o;
  o.truth_period = 0.01;
  o.monitor_period = period;
  o.human_radius = model;
  const auto table = io::readMotionLimits(std::string(HRIPROX_SOURCE_DIR) + "/models/limits/human.yaml");
  for (const scenario::ActorSpec& a : sc.actors)
    o.human_bone_limits.push_back(a.kind == scenario::ActorKind::Human ? io::limitsForBones(table, *a.skeleton)
                                                                       : std::vector<MotionLimits>{});
  return scenario::missedContacts(sc, o, [] { return makeBackend("analytic"); });
}

TEST(MissedContacts, AssemblyTask) {
  if (!hriprox::testing::haveBoxingToes()) GTEST_SKIP() << "no " << hriprox::testing::kBoxingToesBvh;
  const auto sc = io::readScenario(std::string(HRIPROX_SOURCE_DIR) + "/models/scenarios/assembly.yaml");
  const scenario::MissedContacts eq1 = run(*sc, RadiusModel::Paper, 0.05);
  const scenario::MissedContacts reach = run(*sc, RadiusModel::Reachable, 0.05);
  for (const auto& [name, m] : {std::pair{"eq1", eq1}, std::pair{"reachable", reach}})
    std::printf("%-10s instants %zu below %zu missed %zu (worst %.1f mm, first at %.2f s) stop %.2f s, min real %.3f m\n",
                name, m.instants, m.below, m.missed, 1e3 * m.worst_missed, m.first_missed_time, m.stop_time,
                m.min_true_distance);
  EXPECT_EQ(eq1.instants, 10001u);  // 100 s at 100 fps, both ends
  // The human does come within the threshold: the test is not vacuous.
  EXPECT_GT(reach.below, 0u);
  EXPECT_EQ(reach.missed, 0u) << "first at " << reach.first_missed_time << " s";
  EXPECT_GE(reach.stop_time, eq1.stop_time);  // the price of the guarantee
}

TEST(MissedContacts, PeriodsMustAlign) {
  if (!hriprox::testing::haveBoxingToes()) GTEST_SKIP() << "no " << hriprox::testing::kBoxingToesBvh;
  const auto sc = io::readScenario(std::string(HRIPROX_SOURCE_DIR) + "/models/scenarios/crossing.yaml");
  scenario::MissedContactOptions o;
  o.truth_period = 0.01;
  o.monitor_period = 0.015;
  EXPECT_THROW(scenario::missedContacts(*sc, o, [] { return makeBackend("analytic"); }), InputError);
  o.monitor_period = -1.0;
  EXPECT_THROW(scenario::missedContacts(*sc, o, [] { return makeBackend("analytic"); }), InputError);
}

}  // namespace
