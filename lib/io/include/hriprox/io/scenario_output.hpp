// Files of a replay: frames.csv (one row per frame, nothing left out: refused frames are
// rows with their input status), events.json (monitor events) and summary.json (stop
// intervals, minimum distance, pair tests, per-frame time).
#pragma once

#include <ostream>
#include <string>

#include "hriprox/scenario/replay.hpp"

namespace hriprox::io {

// Columns: time; min_distance, link_a, link_b, state, reason, threshold (m: fixed, or the
// protective separation distance), robot_speed (m/s, commanded: MonitorRecord::robot_speed),
// point_a_x … point_b_z (the witness points of min_distance on the robot's and the human's
// dynamic surface, world, m), speed_scale (the fraction of the commanded speed the robot may
// move at, 0 when stopped) and zone (stop, slow, full) of the first monitor (further monitors add the same columns prefixed "<robot>:"); pair_tests; frame_us, query_us,
// frame_cpu_us (wall, backend and CPU time of the frame, µs); one
// "input:<actor>" column per actor; state is RUN or STOP, and reason and input:<actor> are
// spelled as hriprox::toString(Status) (status.hpp: ok, too_close, dropped, non_finite, ...,
// internal_error), the same words as events.json and summary.json. One dynamic-radius column
// per link "<actor>/<link>" (m), and per trace "<name>:value", "<name>:rate",
// "<name>:fdm_rate". Distances and radii in metres; an absent value is empty.
void writeFramesCsv(const scenario::ReplayResult& result, std::ostream& out);
// events.json: {scenario, backend, events: [{robot, time, state, reason, zone, speed_scale,
// distance, link_a, link_b[, message]}]}: one event whenever a monitor's state, reason or zone
// changes; message is the text of what was raised, for internal_error.
void writeEventsJson(const scenario::ReplayResult& result, std::ostream& out);
void writeSummaryJson(const scenario::ReplayResult& result, std::ostream& out);

// 1-based column of a frames.csv header name, 0 when absent (for plot scripts).
int framesCsvColumn(const scenario::ReplayResult& result, const std::string& name);

// Writes the three files into `dir` (created if needed). Throws InputError when the
// directory cannot be written.
void writeReplayFiles(const scenario::ReplayResult& result, const std::string& dir);

}  // namespace hriprox::io
