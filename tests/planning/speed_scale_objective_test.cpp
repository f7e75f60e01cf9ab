// The speed-scale objective (hriprox/ompl/speed_scale_objective.hpp) on the scene of
// tools/examples/plan_pa10.cpp: its directed speed against central differences of the
// witness point through the forward kinematics, its motion cost against length / speed where
// nothing slows the robot, and its ranking of a short slowed path against a longer fast one.
#include <gtest/gtest.h>

#if __has_include("hriprox/ompl/speed_scale_objective.hpp")

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "../../tools/examples/pa10_human_scene.hpp"
#include "hriprox/forward_kinematics.hpp"
#include "hriprox/ompl/joint_space.hpp"
#include "hriprox/ompl/motion_validator.hpp"
#include "hriprox/ompl/speed_scale_objective.hpp"
#include "hriprox/ompl/validity_checker.hpp"

namespace ob = ompl::base;
using namespace hriprox;

namespace {

const std::string kModels = std::string(HRIPROX_SOURCE_DIR) + "/models";

// The operator of the scene stands still, tracked live: a measured approach speed of 0.2 m/s
// instead of ISO 13855's walking 1.6 m/s, whose S_p at rest (0.64 m) would stop the arm
// anywhere near a person 0.85 m from its base.
SpeedScaleObjectiveOptions standing() {
  SpeedScaleObjectiveOptions o;
  o.separation.human_speed = 0.2;
  o.resolution = 0.2;
  return o;
}

// Before any OMPL sampler exists, so the planner is deterministic in each process.
class OmplSeed : public ::testing::Environment {
 public:
  void SetUp() override {
    ompl::RNG::setSeed(7);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  }
};
const auto* const kSeed = ::testing::AddGlobalTestEnvironment(new OmplSeed);

struct PlanningScene {
  examples::Pa10HumanScene scene = examples::makePa10HumanScene(kModels, "analytic");
  std::shared_ptr<ob::RealVectorStateSpace> space = makeJointStateSpace(*scene.robot_model);
  ob::SpaceInformationPtr si = std::make_shared<ob::SpaceInformation>(space);
  std::shared_ptr<OmplValidityChecker> checker;
  PlanningScene() {
    ValidityOptions v;
    v.margin = scene.margin;
    checker = std::make_shared<OmplValidityChecker>(si, scene.service, scene.robot, v);
    si->setStateValidityChecker(checker);
    si->setMotionValidator(std::make_shared<OmplMotionValidator>(si, checker));
    si->setup();
  }
};

TEST(SpeedScaleObjective, DirectedSpeedIsTheWitnessPointsVelocity) {
  PlanningScene st;
  const Skeleton& sk = *st.scene.robot_model;
  SpeedScaleObjective objective(st.si, st.checker, standing());
  const SpeedScaleObjectiveOptions& o = objective.options();
  const std::size_t n = sk.coordinateCount();
  std::vector<double> q(n), qdot(n), qa(n), qb(n);
  std::vector<Eigen::Isometry3d> pa(sk.nodes().size()), pb(sk.nodes().size()), p0(sk.nodes().size());
  int slowed = 0, compared = 0;
  // Along the start → goal swing (through the operator), raised so the clearance stays positive.
  for (int k = 0; k <= 40; ++k) {
    const double t = k / 40.0;
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = st.scene.start[i] + t * (st.scene.goal[i] - st.scene.start[i]);
      qdot[i] = 0.8 * (st.scene.goal[i] - st.scene.start[i]);
    }
    q[1] += examples::degrees(35);  // S2 up: the arm passes above the operator's thighs
    const ClearanceResult c = st.scene.service.clearance(st.scene.robot, q);
    ASSERT_TRUE(c.found);
    if (!(c.distance > 0.01)) continue;
    constexpr double h = 1e-6;
    for (std::size_t i = 0; i < n; ++i) qa[i] = q[i] + h * qdot[i], qb[i] = q[i] - h * qdot[i];
    forwardKinematics(sk, q, Eigen::Isometry3d::Identity(), p0);
    forwardKinematics(sk, qa, Eigen::Isometry3d::Identity(), pa);
    forwardKinematics(sk, qb, Eigen::Isometry3d::Identity(), pb);
    const auto node = static_cast<std::size_t>(sk.bones()[c.closest.a.link].node);
    const Eigen::Vector3d local = p0[node].inverse() * c.closest.point_a;
    const double v = ((pa[node] * local - pb[node] * local) / (2 * h)).dot(c.closest.normal);
    double expected = speedScale(o.separation, c.distance, v, o.scaling.margin);
    if (expected < o.scaling.creep) expected = 0.0;
    const double got = objective.speedScaleAt(q, qdot);
    EXPECT_NEAR(got, expected, 1e-6) << "t " << t << " d " << c.distance << " v " << v;
    ++compared;
    if (got > 0.0 && got < 1.0) ++slowed;
  }
  EXPECT_GE(compared, 25);
  EXPECT_GT(slowed, 3);
}

TEST(SpeedScaleObjective, MotionCostIsTheScaledDuration) {
  PlanningScene st;
  SpeedScaleObjectiveOptions o = standing();
  o.joint_speed = 0.5;
  SpeedScaleObjective objective(st.si, st.checker, o);
  // Far from the operator (arm up and turned away): full speed, cost = length / joint speed.
  std::vector<double> a{examples::degrees(-150), 0, 0, 0, 0, 0, 0}, b{examples::degrees(-100), 0, 0, 0, 0, 0, 0};
  const auto sa = makeJointState(st.space, a), sb = makeJointState(st.space, b);
  const double length = st.si->distance(sa.get(), sb.get());
  EXPECT_NEAR(objective.motionCost(sa.get(), sb.get()).value(), length / 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(objective.meanSpeedScale(sa.get(), sb.get()), 1.0);
  // The swing past the operator, raised as above: slowed, so dearer than its length.
  std::vector<double> c = st.scene.start, d = st.scene.goal;
  c[1] += examples::degrees(35);
  d[1] += examples::degrees(35);
  const auto sc = makeJointState(st.space, c), sd = makeJointState(st.space, d);
  const double swing = st.si->distance(sc.get(), sd.get());
  const double mean = objective.meanSpeedScale(sc.get(), sd.get());
  EXPECT_LT(mean, 0.95);
  EXPECT_GT(objective.motionCost(sc.get(), sd.get()).value(), swing / 0.5 * 1.02);
  EXPECT_EQ(objective.motionCost(sa.get(), sa.get()).value(), 0.0);
  EXPECT_EQ(objective.motionCostHeuristic(sa.get(), sb.get()).value(), 0.0);
  // Options are checked.
  o.scaling.creep = 0.0;
  EXPECT_THROW(SpeedScaleObjective(st.si, st.checker, o), InputError);
  o = {};
  o.joint_speed = -1.0;
  EXPECT_THROW(SpeedScaleObjective(st.si, st.checker, o), InputError);
}

// Two ways from start to goal: the swing past the operator (raised above the thighs) and a
// detour that lifts the arm over the top. Path length prefers the swing; the speed-scaled
// duration prefers the detour, which keeps the robot at full speed. (RRT* on the objective:
// tools/examples/plan_fast_pa10.cpp, run by ctest as plan_fast_pa10_example.)
TEST(SpeedScaleObjective, PrefersPathsThatKeepTheRobotFast) {
  PlanningScene st;
  auto objective = std::make_shared<SpeedScaleObjective>(st.si, st.checker, standing());
  const ob::PathLengthOptimizationObjective length(st.si);
  std::vector<double> a = st.scene.start, b = st.scene.goal, up(a.size(), 0.0);
  a[1] += examples::degrees(35);
  b[1] += examples::degrees(35);
  const auto cost = [&](const std::vector<std::vector<double>>& path, const ob::OptimizationObjective& o) {
    double c = 0.0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
      c += o.motionCost(makeJointState(st.space, path[k]).get(), makeJointState(st.space, path[k + 1]).get()).value();
    return c;
  };
  const std::vector<std::vector<double>> swing{a, b}, detour{a, up, b};
  const double swing_length = cost(swing, length), detour_length = cost(detour, length);
  const double swing_time = cost(swing, *objective), detour_time = cost(detour, *objective);
  std::printf("swing past the operator: %.3f rad, %.3f s scaled; detour over the top: %.3f rad, %.3f s scaled\n",
              swing_length, swing_time, detour_length, detour_time);
  EXPECT_LT(swing_length, detour_length);
  EXPECT_LT(detour_time, swing_time);
  // The README's figures, at its precision.
  EXPECT_NEAR(swing_length, 3.142, 5e-4);
  EXPECT_NEAR(swing_time, 11.023, 5e-4);
  EXPECT_NEAR(detour_length, 3.425, 5e-4);
  EXPECT_NEAR(detour_time, 3.425, 5e-4);
}

}  // namespace

#endif  // OMPL
