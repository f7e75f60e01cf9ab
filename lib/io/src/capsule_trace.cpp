#include "hriprox/io/capsule_trace.hpp"

#include <algorithm>
#include <charconv>

namespace hriprox::io {
namespace {

// The trace's names and rest radii, no frames.
CapsuleTrace traceNames(const scenario::ReplayEngine& engine) {
  CapsuleTrace t;
  const scenario::Scenario& sc = engine.scenario();
  for (std::size_t a = 0; a < sc.actors.size(); ++a) {
    t.actor_names.push_back(sc.actors[a].name);
    t.actor_kinds.push_back(sc.actors[a].kind);
    const ActorTracker& tracker = engine.tracker(a);
    const auto& bones = tracker.skeleton().bones();
    for (std::size_t b = 0; b < bones.size(); ++b) {
      t.link_names.push_back(sc.actors[a].name + "/" + bones[b].name);
      t.link_actor.push_back(a);
      t.surface_radius.push_back(static_cast<float>(tracker.surfaceRadii()[b]));
    }
  }
  return t;
}

// The capsules of the frame the engine has just run into `row` (links × kValues). An actor's
// capsules change only on frames whose input was accepted ("ok"): on any other frame the
// backend kept the last ones, and `row` keeps what it held (the previous frame's), but for the
// first frame.
void capsuleRow(const scenario::ReplayEngine& engine, std::size_t actors, float* row, bool first) {
  std::size_t l = 0;
  for (std::size_t a = 0; a < actors; ++a) {
    const auto capsules = engine.tracker(a).capsules();
    const bool updated = engine.lastInput(a) == Status::Ok;
    for (const Capsule& c : capsules) {
      float* v = row + l * CapsuleTrace::kValues;
      if (updated || first) {
        const double src[CapsuleTrace::kValues] = {c.a.x(), c.a.y(), c.a.z(), c.b.x(), c.b.y(), c.b.z(), c.radius};
        for (std::size_t i = 0; i < CapsuleTrace::kValues; ++i) v[i] = static_cast<float>(src[i]);
      }
      ++l;
    }
  }
}

// The shortest text that reads back as the same float (or double, for the time).
template <typename T>
void put(std::ostream& out, T v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  out.write(buf, end - buf);
}

void writeHeader(std::ostream& out) { out << "frame,time,link,ax,ay,az,bx,by,bz,radius,surface_radius\n"; }

void writeRows(const CapsuleTrace& t, std::size_t frame, double time, const float* row, std::ostream& out) {
  for (std::size_t l = 0; l < t.link_names.size(); ++l) {
    out << frame << ',';
    put(out, time);
    out << ',' << t.link_names[l];
    const float* v = row + l * CapsuleTrace::kValues;
    for (std::size_t i = 0; i < CapsuleTrace::kValues; ++i) {
      out << ',';
      put(out, v[i]);
    }
    out << ',';
    put(out, t.surface_radius[l]);
    out << '\n';
  }
}

}  // namespace

CapsuleTrace beginCapsuleTrace(const scenario::ReplayEngine& engine) {
  CapsuleTrace t = traceNames(engine);
  t.time.reserve(engine.frameCount());
  t.values.reserve(engine.frameCount() * t.link_names.size() * CapsuleTrace::kValues);
  return t;
}

void recordCapsules(const scenario::ReplayEngine& engine, CapsuleTrace& t) {
  const std::size_t done = engine.framesDone();
  if (done == 0 || t.frameCount() >= done) return;
  const std::size_t width = t.link_names.size() * CapsuleTrace::kValues;
  const bool first = t.frameCount() == 0;
  t.time.push_back(engine.lastFrame().record.time);
  const std::size_t row = t.values.size();
  t.values.resize(row + width);
  if (!first) std::copy_n(t.values.begin() + static_cast<std::ptrdiff_t>(row - width), width, t.values.begin() + static_cast<std::ptrdiff_t>(row));
  capsuleRow(engine, t.actor_names.size(), t.values.data() + row, first);
}

void writeCapsulesCsv(const CapsuleTrace& t, std::ostream& out) {
  writeHeader(out);
  for (std::size_t f = 0; f < t.frameCount(); ++f) writeRows(t, f, t.time[f], t.at(f, 0), out);
}

CapsuleCsvWriter::CapsuleCsvWriter(const scenario::ReplayEngine& engine, std::ostream& out)
    : names_(traceNames(engine)), row_(names_.link_names.size() * CapsuleTrace::kValues, 0.0f), out_(out) {
  writeHeader(out_);
}

void CapsuleCsvWriter::write(const scenario::ReplayEngine& engine) {
  const std::size_t done = engine.framesDone();
  if (done == 0 || frames_ >= done) return;
  capsuleRow(engine, names_.actor_names.size(), row_.data(), frames_ == 0);
  writeRows(names_, frames_, engine.lastFrame().record.time, row_.data(), out_);
  ++frames_;
}

}  // namespace hriprox::io
