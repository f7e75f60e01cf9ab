// Plans a PA-10 motion past a standing operator that stays fast under speed and separation
// monitoring: RRT* on hriprox::SpeedScaleObjective (the motion's duration when the monitor
// scales the speed), against the straight swing past the operator. Prints both, with their
// joint-space length, speed-scaled duration and mean speed scale.
//
//   plan_fast_pa10 [--iterations N] [--human-speed V] [--joint-speed W] [--models DIR]
// Exit status 0 when a valid path was found that is faster under the monitor than the swing,
// 1 otherwise, 2 on bad arguments. Tested by tests/planning/speed_scale_objective_test.cpp
// (the same scene and objective) and run by ctest (plan_fast_pa10_example).
#include <cstdio>
#include <string>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "hriprox/ompl/joint_space.hpp"
#include "hriprox/ompl/motion_validator.hpp"
#include "hriprox/ompl/speed_scale_objective.hpp"
#include "hriprox/ompl/validity_checker.hpp"
#include "pa10_human_scene.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace hriprox;

int main(int argc, char** argv) {
  std::string models = std::string(HRIPROX_SOURCE_DIR) + "/models";
  int iterations = 600;
  SpeedScaleObjectiveOptions options;
  // The operator stands still, tracked live: a measured approach speed, not ISO 13855's 1.6 m/s
  // of walking, whose S_p at rest (0.64 m) would stop the arm anywhere near them.
  options.separation.human_speed = 0.2;
  options.resolution = 0.2;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    try {
      if (key == "--iterations") iterations = std::stoi(value);
      else if (key == "--human-speed") options.separation.human_speed = std::stod(value);
      else if (key == "--joint-speed") options.joint_speed = std::stod(value);
      else if (key == "--models") models = value;
      else throw std::invalid_argument(key);
    } catch (const std::exception&) {
      std::fprintf(stderr, "plan_fast_pa10: bad option %s %s\n", key.c_str(), value.c_str());
      return 2;
    }
  }
  try {
    ompl::RNG::setSeed(7);  // before any sampler exists
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    examples::Pa10HumanScene scene = examples::makePa10HumanScene(models);
    auto space = makeJointStateSpace(*scene.robot_model);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    ValidityOptions validity;
    validity.margin = scene.margin;
    auto checker = std::make_shared<OmplValidityChecker>(si, scene.service, scene.robot, validity);
    si->setStateValidityChecker(checker);
    si->setMotionValidator(std::make_shared<OmplMotionValidator>(si, checker));
    si->setup();
    auto objective = std::make_shared<SpeedScaleObjective>(si, checker, options);

    const auto report = [&](const char* what, const std::vector<const ob::State*>& states) {
      double length = 0.0, duration = 0.0, scaled = 0.0;
      for (std::size_t k = 0; k + 1 < states.size(); ++k) {
        const double l = si->distance(states[k], states[k + 1]);
        length += l;
        duration += objective->motionCost(states[k], states[k + 1]).value();
        scaled += l * objective->meanSpeedScale(states[k], states[k + 1]);
      }
      std::printf("%-40s %6.3f rad  %7.3f s at %.2f rad/s under scaling  mean speed scale %.3f\n", what, length,
                  duration, options.joint_speed, length > 0.0 ? scaled / length : 1.0);
      return duration;
    };
    const auto start = makeJointState(space, scene.start), goal = makeJointState(space, scene.goal);
    const double swing = report("straight swing past the operator", {start.get(), goal.get()});

    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    pdef->setOptimizationObjective(objective);
    auto planner = std::make_shared<og::RRTstar>(si);
    planner->setRange(0.5);
    planner->setGoalBias(0.2);
    planner->setProblemDefinition(pdef);
    planner->setup();
    int checks = 0;  // iterations, not a time budget: the same result on any machine
    if (planner->solve(ob::PlannerTerminationCondition([&] { return ++checks > iterations; })) !=
        ob::PlannerStatus::EXACT_SOLUTION) {
      std::printf("no path found in %d iterations\n", iterations);
      return 1;
    }
    const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<const ob::State*> states;
    for (std::size_t k = 0; k < path.getStateCount(); ++k) states.push_back(path.getState(k));
    const double planned = report("RRT* on the speed-scaled duration", states);
    const bool valid = path.check();
    std::printf("planned path: %zu waypoints, %s, %s than the swing\n", path.getStateCount(),
                valid ? "valid" : "INVALID", planned < swing ? "faster" : "not faster");
    return valid && planned < swing ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plan_fast_pa10: %s\n", e.what());
    return 1;
  }
}
