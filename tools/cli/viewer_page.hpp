// The 3D replay page: viewer.html, one self-contained file (three.js, the script and the
// replay's data inlined; no server, no network) that plays a replay's capsules, witness
// segments and monitor states. Written by `hriprox replay` and `hriprox demo` beside
// frames.csv and capsules.csv (the trace it draws, for other tools), for replays of at most
// kViewerMaxFrames frames (replay_support.hpp).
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

// Writes `dir`/viewer.html (beside frames.csv, whose speed_scale columns it reads) from a
// replay that kept its frames. Returns the page's path, or "" when hriprox was built without
// it. Throws InputError when the file cannot be written.
std::string writeViewerPage(const scenario::Scenario& scenario, const scenario::ReplayResult& result,
                            const io::CapsuleTrace& capsules, const std::string& dir);

}  // namespace hriprox::cli
