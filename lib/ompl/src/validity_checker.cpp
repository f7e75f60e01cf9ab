#include "hriprox/ompl/validity_checker.hpp"

#include <cmath>
#include <string>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "hriprox/error.hpp"
#include "hriprox/ompl/joint_space.hpp"

namespace hriprox {

OmplValidityChecker::OmplValidityChecker(const ::ompl::base::SpaceInformationPtr& si,
                                         const ProximityService& scene, RobotId robot,
                                         ValidityOptions options)
    : ::ompl::base::StateValidityChecker(si),
      robot_(robot),
      dof_(scene.robotSkeleton(robot).coordinateCount()),
      options_(options),
      prototype_(scene.clone()) {
  if (std::isnan(options_.margin)) throw InputError("", 0, "margin", "expected a number (m), got NaN");
  const auto* space = dynamic_cast<const ::ompl::base::RealVectorStateSpace*>(si->getStateSpace().get());
  if (space == nullptr || space->getDimension() != dof_)
    throw InputError("", 0, "state space",
                     "expected a RealVectorStateSpace of " + std::to_string(dof_) +
                         " joint coordinates (see makeJointStateSpace)");
  const bool exact = options_.exact.value_or(scene.backendAccuracy().isExact());
  specs_.clearanceComputationType = exact ? ::ompl::base::StateValidityCheckerSpecs::EXACT
                                          : ::ompl::base::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE;
}

std::unique_ptr<ProximityService> OmplValidityChecker::acquire() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ++checks_;
  if (!pool_.empty()) {
    std::unique_ptr<ProximityService> scene = std::move(pool_.back());
    pool_.pop_back();
    return scene;
  }
  // First call on one more thread: grow the pool (the only allocation after warm-up).
  pool_.reserve(pool_.size() + 8);
  return std::make_unique<ProximityService>(prototype_.clone());
}

void OmplValidityChecker::release(std::unique_ptr<ProximityService> scene) const {
  std::lock_guard<std::mutex> lock(mutex_);
  pool_.push_back(std::move(scene));
}

bool OmplValidityChecker::isValid(const ::ompl::base::State* state) const {
  const std::span<const double> q = jointValues(state, dof_);
  for (double v : q)
    if (!std::isfinite(v)) return false;
  Lease scene(*this);
  if (!(*scene).withinLimits(robot_, q)) return false;
  return (*scene).isFree(robot_, q, options_.margin);
}

bool OmplValidityChecker::isValid(const ::ompl::base::State* state, double& dist) const {
  const std::span<const double> q = jointValues(state, dof_);
  for (double v : q)
    if (!std::isfinite(v)) {
      dist = -std::numeric_limits<double>::infinity();
      return false;
    }
  Lease scene(*this);
  ClearanceResult result;
  (*scene).clearance(robot_, q, std::numeric_limits<double>::infinity(), result);
  dist = result.distance;
  return (*scene).withinLimits(robot_, q) && result.distance > options_.margin &&
         !(result.self_distance <= (*scene).selfMargin(robot_));
}

double OmplValidityChecker::clearance(const ::ompl::base::State* state) const {
  return closest(state).distance;
}

ClearanceResult OmplValidityChecker::closest(const ::ompl::base::State* state) const {
  const std::span<const double> q = jointValues(state, dof_);
  Lease scene(*this);
  ClearanceResult result;
  (*scene).clearance(robot_, q, std::numeric_limits<double>::infinity(), result);
  return result;
}

void OmplValidityChecker::syncFrom(const ProximityService& scene) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (prototype_.sameLayout(scene))
    prototype_.copyStateFrom(scene);
  else
    prototype_ = scene.clone();
  for (auto& copy : pool_) {
    if (copy->sameLayout(prototype_))
      copy->copyStateFrom(prototype_);
    else
      *copy = prototype_.clone();
  }
}

std::size_t OmplValidityChecker::checks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return checks_;
}

}  // namespace hriprox
