// Shared by `hriprox replay` and `hriprox demo`: run a scenario with a progress bar, writing
// its files as it goes, and render its plots with gnuplot (tools/plots/timeseries.gp).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "hriprox/io/capsule_trace.hpp"
#include "hriprox/scenario/replay.hpp"
#include "hriprox/scenario/scenario.hpp"

namespace hriprox::cli {

// The 3D replay page holds every frame, so the frames are kept in memory for it only up to
// this many (30 minutes at the scenarios' 20 Hz; the assembly cell's page is 5.7 MB for its
// 2001 frames, so some 100 MB at this length): a longer replay streams and has no page.
inline constexpr std::size_t kViewerMaxFrames = 36000;

struct ReplayRun {
  // The summary and the events; the per-frame records only when kept (kept_frames).
  scenario::ReplayResult result;
  io::CapsuleTrace capsules;  // what the backend held in every frame (for viewer.html), when kept
  bool kept_frames = false;
};

// Replays `scenario` with the backend called `backend` and writes `dir`/frames.csv and
// capsules.csv as it goes, then events.json and summary.json (io::ReplayFilesWriter): memory
// does not grow with the frames. The frames and capsules are kept as well when the replay page
// can be written (hriprox built with it, at most `viewer_frames` frames). On a terminal
// (standard error) a progress bar appears once the run has taken longer than a second;
// otherwise it is quiet. Throws InputError when a file cannot be written.
ReplayRun runReplay(std::shared_ptr<const scenario::Scenario> scenario, const std::string& backend,
                    const std::string& label, const std::string& dir,
                    std::size_t viewer_frames = kViewerMaxFrames);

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
