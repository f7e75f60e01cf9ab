// Reader of scenario files (models/scenarios/*.yaml, format in models/README.md, "scenarios/"):
// actors with their models, placements, motion sources and root paths, the sampling period,
// noise, monitor settings and checked pairs. Errors name the file, line and key.
#pragma once

#include <memory>
#include <string>

#include "hriprox/scenario/motion_source.hpp"
#include "hriprox/scenario/scenario.hpp"
#include "hriprox/skeleton.hpp"

namespace hriprox::io {

// Reads a scenario; relative paths inside it are relative to the file's directory.
std::shared_ptr<scenario::Scenario> readScenario(const std::string& path);
// The same from text; `base_dir` resolves relative paths ("" = current directory).
std::shared_ptr<scenario::Scenario> parseScenario(const std::string& text, const std::string& source,
                                                  const std::string& base_dir);

// A joint-trajectory CSV: a header `time,<coordinate>,…` naming coordinates of `skeleton`
// (any subset, any order; the others stay 0), then one row per sample, times increasing (s).
// `angle_scale` multiplies angular values (π/180 for degrees). Errors name file, line, column.
std::shared_ptr<scenario::JointTable> readJointCsv(const std::string& path, const Skeleton& skeleton,
                                                   double angle_scale = 1.0);

}  // namespace hriprox::io
