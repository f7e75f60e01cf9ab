// Shared by `hriprox replay` and `hriprox demo`: run a scenario with a progress bar, recording
// its capsules, and render its plots with gnuplot (tools/plots/timeseries.gp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hriprox/io/capsule_trace.hpp"
#include "hriprox/scenario/replay.hpp"
#include "hriprox/scenario/scenario.hpp"

namespace hriprox::cli {

struct ReplayRun {
  scenario::ReplayResult result;
  io::CapsuleTrace capsules;  // what the backend held in every frame (for viewer.html)
};

// Replays `scenario` with the backend called `backend`. On a terminal (standard error) a
// progress bar appears once the run has taken longer than a second; otherwise it is quiet.
ReplayRun runReplay(std::shared_ptr<const scenario::Scenario> scenario, const std::string& backend,
                    const std::string& label);

struct PlotOutcome {
  bool rendered = false;           // false when gnuplot is missing or failed
  std::vector<std::string> files;  // written PNG and SVG files
  std::string note;                // why nothing was rendered
};

// Fig. 6 (robot link radii), Fig. 7 (human link radii), Fig. 4 (FDM vs adaptive rate) and the
// minimum distance with threshold and stop intervals, as PNG and SVG in `dir`, from
// `dir`/frames.csv (written before).
PlotOutcome writeReplayPlots(const scenario::Scenario& scenario, const scenario::ReplayResult& result,
                             const std::string& dir);

}  // namespace hriprox::cli
