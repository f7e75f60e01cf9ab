// Private helpers of the YAML readers: typed access to yaml-cpp nodes whose failures raise
// InputError with the file, the 1-based line and the key, and a check for unknown keys.
#pragma once

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

#include "hriprox/error.hpp"

namespace hriprox::io::yaml {

inline long lineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

// A mapping node with its source and the path of keys that led to it (for messages).
class Fields {
 public:
  Fields(const YAML::Node& node, std::string source, std::string path, long line)
      : node_(node), source_(std::move(source)), path_(std::move(path)), line_(line) {
    if (!node_.IsMap()) fail(path_, line_, "expected a mapping of keys");
  }

  [[noreturn]] void fail(const std::string& key, long line, const std::string& expected) const {
    throw InputError(source_, line, key, expected);
  }
  std::string keyPath(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  const std::string& source() const { return source_; }
  long line() const { return line_; }

  // Throws for a key that is not in `allowed` (typos must not be ignored silently).
  void allowOnly(std::initializer_list<std::string_view> allowed) const {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string key = it->first.Scalar();
      bool known = false;
      for (std::string_view a : allowed) known = known || key == a;
      if (!known) {
        std::string list;
        for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(keyPath(key), lineOf(it->first), "an unknown key; expected one of: " + list);
      }
    }
  }

  bool has(std::string_view key) const { return static_cast<bool>(node_[std::string(key)]); }
  YAML::Node raw(std::string_view key) const { return node_[std::string(key)]; }
  long lineOfKey(std::string_view key) const {
    for (auto it = node_.begin(); it != node_.end(); ++it)
      if (it->first.Scalar() == key) return lineOf(it->first);
    return line_;
  }

  YAML::Node required(std::string_view key) const {
    YAML::Node v = node_[std::string(key)];
    if (!v) fail(keyPath(key), line_, "the required key '" + std::string(key) + "' is missing");
    return v;
  }

  std::string string(std::string_view key) const { return asString(required(key), keyPath(key)); }
  std::string string(std::string_view key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
  }
  double number(std::string_view key) const { return asNumber(required(key), keyPath(key)); }
  double number(std::string_view key, double fallback) const { return has(key) ? number(key) : fallback; }
  Eigen::Vector3d vector3(std::string_view key) const {
    return asVector(required(key), keyPath(key), 3).head<3>();
  }
  Eigen::Vector3d vector3(std::string_view key, const Eigen::Vector3d& fallback) const {
    return has(key) ? vector3(key) : fallback;
  }
  bool boolean(std::string_view key, bool fallback) const {
    if (!has(key)) return fallback;
    YAML::Node v = raw(key);
    bool out = false;
    if (!v.IsScalar() || !YAML::convert<bool>::decode(v, out))
      fail(keyPath(key), lineOf(v), "expected true or false");
    return out;
  }

  std::string asString(const YAML::Node& v, const std::string& key) const {
    if (!v.IsScalar() || v.Scalar().empty()) fail(key, lineOf(v), "expected a non-empty text value");
    return v.Scalar();
  }
  double asNumber(const YAML::Node& v, const std::string& key) const {
    if (!v.IsScalar()) fail(key, lineOf(v), "expected a number");
    const std::string& s = v.Scalar();
    std::size_t used = 0;
    double out = 0;
    try {
      out = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() || !std::isfinite(out))
      fail(key, lineOf(v), "expected a finite number, got '" + s + "'");
    return out;
  }
  Eigen::VectorXd asVector(const YAML::Node& v, const std::string& key, int size) const {
    if (!v.IsSequence() || static_cast<int>(v.size()) != size)
      fail(key, lineOf(v), "expected a list of " + std::to_string(size) + " numbers");
    Eigen::VectorXd out(size);
    for (int i = 0; i < size; ++i) out[i] = asNumber(v[static_cast<std::size_t>(i)], key);
    return out;
  }

 private:
  YAML::Node node_;
  std::string source_;
  std::string path_;
  long line_;
};

// Parses YAML text; syntax errors become InputError with the line. yaml-cpp parses nested
// collections by recursion and stops it itself (DeepRecursion, some 500 levels): the files
// read here nest 5 deep at most, and the readers walk the nodes without recursion.
inline YAML::Node load(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(source, e.mark.line + 1, "",
                     "YAML nested less deeply (the parser stops at " + std::to_string(e.depth()) + " levels of recursion)");
  } catch (const YAML::ParserException& e) {
    throw InputError(source, e.mark.line + 1, "", "well-formed YAML (" + e.msg + ")");
  }
}

std::string readTextFile(const std::string& path);

}  // namespace hriprox::io::yaml
