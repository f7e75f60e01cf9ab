// Reader of scenario files (models/scenarios/*.yaml, format in models/README.md, "scenarios/"):
// actors with their models, placements, motion sources and root paths, the sampling period,
// noise, monitor settings and checked pairs. Errors name the file, line and key.
#pragma once

#include <memory>
#include <string>

#include "hriprox/io/joint_csv.hpp"  // readJointCsv, the reader of `motion: {csv: …}`
#include "hriprox/scenario/motion_source.hpp"
#include "hriprox/scenario/scenario.hpp"
#include "hriprox/skeleton.hpp"

namespace hriprox::io {

// Reads a scenario; relative paths inside it are relative to the file's directory.
std::shared_ptr<scenario::Scenario> readScenario(const std::string& path);
// The same from text; `base_dir` resolves relative paths ("" = current directory).
std::shared_ptr<scenario::Scenario> parseScenario(const std::string& text, const std::string& source,
                                                  const std::string& base_dir);

}  // namespace hriprox::io
