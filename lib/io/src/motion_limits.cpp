#include "hriprox/io/motion_limits.hpp"

#include "yaml_fields.hpp"

namespace hriprox::io {
namespace {

using yaml::Fields;
using yaml::lineOf;

// Every key is optional: an entry overrides only what it names, on top of `base`.
MotionLimits readLimits(const Fields& f, const std::string& path, MotionLimits base) {
  const auto bound = [&](const char* key, double fallback, bool zero_ok) {
    if (!f.has(key)) return fallback;
    const double v = f.number(key);
    if (zero_ok ? !(v >= 0.0) : !(v > 0.0))
      f.fail(f.keyPath(key), f.lineOfKey(key), zero_ok ? "a finite bound >= 0" : "a finite bound > 0");
    return v;
  };
  base.max_speed = bound("max_speed", base.max_speed, false);
  base.max_acceleration = bound("max_acceleration", base.max_acceleration, true);
  base.position_noise = bound("position_noise", base.position_noise, true);
  base.velocity_error = bound("velocity_error", base.velocity_error, true);
  try {
    validate(base, path);
  } catch (const InputError& e) {
    f.fail(e.field(), f.line(), e.expected());
  }
  return base;
}

}  // namespace

MotionLimitsTable parseMotionLimits(const std::string& text, const std::string& source) {
  const YAML::Node root = yaml::load(text, source);
  Fields top(root, source, "", lineOf(root));
  top.allowOnly({"default", "parts"});
  MotionLimitsTable table;
  table.source = source;
  {
    Fields d(top.required("default"), source, "default", top.lineOfKey("default"));
    d.allowOnly({"max_speed", "max_acceleration", "position_noise", "velocity_error"});
    table.fallback = readLimits(d, "default", MotionLimits{});
  }
  if (!top.has("parts")) return table;
  const YAML::Node list = top.raw("parts");
  if (!list.IsSequence()) top.fail("parts", lineOf(list), "a list of {bones: [...], limits}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "parts[" + std::to_string(i) + "]";
    Fields p(list[i], source, path, lineOf(list[i]));
    p.allowOnly({"bones", "max_speed", "max_acceleration", "position_noise", "velocity_error"});
    BoneLimits entry;
    entry.line = p.line();
    const YAML::Node names = p.required("bones");
    if (!names.IsSequence() || names.size() == 0)
      p.fail(p.keyPath("bones"), lineOf(names), "a non-empty list of bone names");
    for (std::size_t k = 0; k < names.size(); ++k) entry.bones.push_back(p.asString(names[k], p.keyPath("bones")));
    entry.limits = readLimits(p, path, table.fallback);
    table.parts.push_back(std::move(entry));
  }
  return table;
}

MotionLimitsTable readMotionLimits(const std::string& path) { return parseMotionLimits(yaml::readTextFile(path), path); }

std::vector<MotionLimits> limitsForBones(const MotionLimitsTable& table, const Skeleton& skeleton, bool strict) {
  std::vector<MotionLimits> out(skeleton.bones().size(), table.fallback);
  std::vector<long> set_at(out.size(), 0);
  for (const BoneLimits& part : table.parts) {
    for (const std::string& name : part.bones) {
      const int b = skeleton.findBone(name);
      if (b < 0) {
        if (!strict) continue;
        std::string known;
        for (const Bone& bone : skeleton.bones()) known += (known.empty() ? "" : ", ") + bone.name;
        throw InputError(table.source, part.line, "bones", "a bone of '" + skeleton.name + "' (" + known + "), got '" + name + "'");
      }
      const auto k = static_cast<std::size_t>(b);
      if (set_at[k] != 0)
        throw InputError(table.source, part.line, "bones",
                         "each bone in one entry only; '" + name + "' is also on line " + std::to_string(set_at[k]));
      set_at[k] = part.line;
      out[k] = part.limits;
    }
  }
  return out;
}

}  // namespace hriprox::io
