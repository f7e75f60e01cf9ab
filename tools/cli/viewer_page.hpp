// The 3D replay page: viewer.html, one self-contained file (three.js, the script and the
// replay's data inlined; no server, no network) that plays a replay's capsules, witness
// segments and monitor states. Written by `hriprox replay` and `hriprox demo` beside
// frames.csv, together with capsules.csv (the trace it draws, for other tools).
#pragma once

#include <string>

#include "hriprox/io/capsule_trace.hpp"
#include "hriprox/scenario/replay.hpp"
#include "hriprox/scenario/scenario.hpp"

namespace hriprox::cli {

// False when hriprox was built without the page (-DHRIPROX_VIEWER=OFF).
bool viewerAvailable();

// The page for one replay, as text.
std::string viewerPage(const scenario::Scenario& scenario, const scenario::ReplayResult& result,
                       const io::CapsuleTrace& capsules);

// Writes `dir`/capsules.csv and, when available, `dir`/viewer.html. Returns the page's path,
// or "" when hriprox was built without it. Throws InputError when a file cannot be written.
std::string writeViewerFiles(const scenario::Scenario& scenario, const scenario::ReplayResult& result,
                             const io::CapsuleTrace& capsules, const std::string& dir);

}  // namespace hriprox::cli
