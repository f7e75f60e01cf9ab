// A planner outside hriprox: the installed hriprox::ompl adapter checks PA-10 states against a
// ball through OMPL's SpaceInformation. Exit status 0 when the upright arm (clearance 0.764 m,
// see main.cpp) is valid under a 0.5 m margin, invalid under a 0.8 m margin, and a state
// outside the joint limits is refused.
#include <hriprox/backends.hpp>
#include <hriprox/io/model_file.hpp>
#include <hriprox/ompl/joint_space.hpp>
#include <hriprox/ompl/validity_checker.hpp>
#include <ompl/base/SpaceInformation.h>

#include <cstdio>
#include <memory>
#include <vector>

int main() {
  auto pa10 = std::make_shared<const hriprox::Skeleton>(hriprox::io::loadSkeleton(MODELS_DIR "/robots/pa10.yaml"));
  hriprox::ProximityService scene(hriprox::makeBackend("analytic"));
  const hriprox::RobotId robot = scene.addRobot("pa10", pa10);
  scene.addObstacle("ball", hriprox::Sphere{{1.0, 0.0, 0.5}, 0.1});

  auto space = hriprox::makeJointStateSpace(*pa10);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  hriprox::ValidityOptions loose, tight;
  loose.margin = 0.5;
  tight.margin = 0.8;
  const hriprox::OmplValidityChecker keeps_half_a_metre(si, scene, robot, loose);
  const hriprox::OmplValidityChecker keeps_0_8(si, scene, robot, tight);

  const std::vector<double> upright(pa10->coordinateCount(), 0.0);
  std::vector<double> beyond = upright;
  beyond[0] = 4.0;  // S1 turns at most 177° (3.089 rad)
  const auto a = hriprox::makeJointState(space, upright);
  const auto b = hriprox::makeJointState(space, beyond);
  const bool ok = keeps_half_a_metre.isValid(a.get()) && !keeps_0_8.isValid(a.get()) &&
                  !keeps_half_a_metre.isValid(b.get());
  std::printf("OMPL checker: upright clearance %.6f m; valid at 0.5 m margin %d, at 0.8 m %d; beyond limits %d\n",
              keeps_half_a_metre.clearance(a.get()), keeps_half_a_metre.isValid(a.get()), keeps_0_8.isValid(a.get()),
              keeps_half_a_metre.isValid(b.get()));
  return ok ? 0 : 1;
}
