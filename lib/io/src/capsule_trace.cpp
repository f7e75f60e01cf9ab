#include "hriprox/io/capsule_trace.hpp"

#include <algorithm>
#include <charconv>

namespace hriprox::io {

CapsuleTrace beginCapsuleTrace(const scenario::ReplayEngine& engine) {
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
  t.time.reserve(engine.frameCount());
  t.values.reserve(engine.frameCount() * t.link_names.size() * CapsuleTrace::kValues);
  return t;
}

void recordCapsules(const scenario::ReplayEngine& engine, CapsuleTrace& t) {
  const scenario::ReplayResult& r = engine.result();
  if (r.frameCount() == 0 || t.frameCount() >= r.frameCount()) return;
  const std::size_t f = r.frameCount() - 1;
  const std::size_t links = t.link_names.size();
  const bool first = t.frameCount() == 0;
  t.time.push_back(r.frames[f].time);
  const std::size_t row = t.values.size();
  t.values.resize(row + links * CapsuleTrace::kValues);
  std::size_t l = 0;
  for (std::size_t a = 0; a < t.actor_names.size(); ++a) {
    const auto capsules = engine.tracker(a).capsules();
    const bool updated = r.input(f, a) == Status::Ok;
    for (const Capsule& c : capsules) {
      float* v = t.values.data() + row + l * CapsuleTrace::kValues;
      if (updated || first) {
        const double src[CapsuleTrace::kValues] = {c.a.x(), c.a.y(), c.a.z(), c.b.x(), c.b.y(), c.b.z(), c.radius};
        for (std::size_t i = 0; i < CapsuleTrace::kValues; ++i) v[i] = static_cast<float>(src[i]);
      } else {
        std::copy_n(v - links * CapsuleTrace::kValues, CapsuleTrace::kValues, v);
      }
      ++l;
    }
  }
}

void writeCapsulesCsv(const CapsuleTrace& t, std::ostream& out) {
  out << "frame,time,link,ax,ay,az,bx,by,bz,radius,surface_radius\n";
  char buf[32];
  // The shortest text that reads back as the same float (or double, for the time).
  auto put = [&](auto v) {
    const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
    out.write(buf, end - buf);
  };
  for (std::size_t f = 0; f < t.frameCount(); ++f) {
    for (std::size_t l = 0; l < t.link_names.size(); ++l) {
      out << f << ',';
      put(t.time[f]);
      out << ',' << t.link_names[l];
      const float* v = t.at(f, l);
      for (std::size_t i = 0; i < CapsuleTrace::kValues; ++i) {
        out << ',';
        put(v[i]);
      }
      out << ',';
      put(t.surface_radius[l]);
      out << '\n';
    }
  }
}

}  // namespace hriprox::io
