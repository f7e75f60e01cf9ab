// Well-formed inputs of hostile size, generated at test time (nothing large is committed):
// chains and nesting of any depth, and frame counts, for the readers' tests, the reader
// scaling benchmarks (bench/readers_bench.cpp) and the fuzz seeds.
#pragma once

#include <cstddef>
#include <string>

namespace hriprox::testing {

// A BVH chain of `joints` joints, each nested in the previous one (depth = joints), with
// `frames` frames of 3 rotations per joint plus the root's 3 positions; the header declares
// `declared_frames` (default: as many as there are).
inline std::string bvhChain(std::size_t joints, std::size_t frames, long declared_frames = -1) {
  std::string s = "HIERARCHY\nROOT j0\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (std::size_t i = 1; i < joints; ++i)
    s += "JOINT j" + std::to_string(i) + "\n{\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n";
  s += "End Site\n{\n  OFFSET 0 1 0\n}\n";
  for (std::size_t i = 0; i < joints; ++i) s += "}\n";
  s += "MOTION\nFrames: " + std::to_string(declared_frames < 0 ? static_cast<long>(frames) : declared_frames) +
       "\nFrame Time: 0.01\n";
  std::string row = "0 0 0";
  for (std::size_t i = 0; i < joints; ++i) row += " 1.5 -2.25 3";
  row += '\n';
  for (std::size_t f = 0; f < frames; ++f) s += row;
  return s;
}

// A URDF chain of `links` links joined by revolute joints, each link with a cylinder.
inline std::string urdfChain(std::size_t links) {
  std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n";
  for (std::size_t i = 0; i < links; ++i)
    s += "  <link name=\"l" + std::to_string(i) +
         "\"><collision><geometry><cylinder radius=\"0.05\" length=\"0.1\"/></geometry></collision></link>\n";
  for (std::size_t i = 1; i < links; ++i)
    s += "  <joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" + std::to_string(i - 1) +
         "\"/><child link=\"l" + std::to_string(i) +
         "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  s += "</robot>\n";
  return s;
}

// A URDF whose first link holds elements nested `depth` deep.
inline std::string urdfNested(std::size_t depth) {
  std::string s = "<robot name=\"deep\">\n<link name=\"a\">";
  for (std::size_t i = 0; i < depth; ++i) s += "<x>";
  for (std::size_t i = 0; i < depth; ++i) s += "</x>";
  s += "</link>\n</robot>\n";
  return s;
}

// A model YAML chain of `nodes` revolute nodes, each with a bone to the next.
inline std::string modelYamlChain(std::size_t nodes) {
  std::string s = "name: chain\nnodes:\n  - name: n0\n    bone: {to: n1, radius: 0.05}\n";
  for (std::size_t i = 1; i < nodes; ++i) {
    s += "  - name: n" + std::to_string(i) + "\n    parent: n" + std::to_string(i - 1) +
         "\n    offset: [0, 0, 0.1]\n    joint: {type: revolute, axis: [0, 0, 1], lower: -1, upper: 1}\n";
    s += i + 1 < nodes ? "    bone: {to: n" + std::to_string(i + 1) + ", radius: 0.05}\n"
                       : "    bone: {end: [0, 0, 0.1], radius: 0.05}\n";
  }
  return s;
}

// YAML whose value under `key` is a flow sequence nested `depth` deep.
inline std::string yamlNested(const std::string& key, std::size_t depth) {
  return key + ": " + std::string(depth, '[') + std::string(depth, ']') + "\n";
}

}  // namespace hriprox::testing
