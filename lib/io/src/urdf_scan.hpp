// Private helpers of the URDF reader: one linear pass over the XML text before urdfdom sees
// it. urdfdom parses with TinyXML, which recurses once per level of element nesting (a file
// nested 10^5 deep overflows the stack inside it) and builds its tree with shared pointers
// before it checks it (a joint graph that is not a tree leaks). The pass refuses both with
// the line, and records where each link and joint is, so messages can name their lines
// without searching the text once per element (which made reading quadratic in the links).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

namespace hriprox::io::urdf_scan {

// Deepest element nesting accepted. A URDF nests 5 deep (robot, link, collision, geometry,
// mesh); extensions a few more (robot, gazebo, sensor, imu, angular_velocity, x, noise, mean:
// 8). TinyXML walks from each node it parses up to the document, so reading costs elements x
// depth: at 256 the URDF fuzz target ran 5.8 times slower than at 32 on its corpus.
inline constexpr std::size_t kMaxDepth = 32;

struct ElementLines {
  // 1-based line of the first <link>, <joint> and <robot> element of each name, outside
  // comments.
  std::map<std::string, long, std::less<>> links, joints, robots;

  static long find(const std::map<std::string, long, std::less<>>& lines, std::string_view name) {
    const auto it = lines.find(name);
    return it == lines.end() ? 0 : it->second;
  }
};

// Throws InputError (source, line) for nesting deeper than kMaxDepth and for joints that do
// not form a tree: a joint that is its own parent, a link that is the child of two joints, a
// loop of joints. What the pass cannot read (malformed XML) it leaves to urdfdom. Linear in
// the size of the text (n log n in the number of elements).
ElementLines scan(std::string_view xml, const std::string& source);

// urdfdom does not know <capsule> (a Drake and SDF extension): it is handed to urdfdom as a
// cylinder with a negative length, a value no valid cylinder has, and read back as a capsule.
// Linear in the size of the text.
std::string capsulesAsCylinders(std::string_view xml);

}  // namespace hriprox::io::urdf_scan
