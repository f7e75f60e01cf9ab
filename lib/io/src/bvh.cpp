#include "hriprox/io/bvh.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <algorithm>
#include <numbers>

#include "hriprox/error.hpp"
#include "hriprox/io/data_path.hpp"

namespace hriprox::io {
namespace {

// The largest `Frames:` count accepted (memory follows the frames the file holds, not this).
constexpr double kMaxBvhFrames = 1e9;

// Splits lines into whitespace-separated tokens and remembers each token's line, so that any
// error can name where it happened.
class Tokens {
 public:
  Tokens(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  // Next token of the hierarchy part; empty at the end of the file.
  std::string_view next() {
    while (pos_ >= line_tokens_.size()) {
      if (!readLine()) return {};
    }
    last_line_ = line_;
    return line_tokens_[pos_++];
  }
  std::string_view expectAny(const char* what) {
    const std::string_view t = next();
    if (t.empty()) fail(what, "the file ends here");
    return t;
  }
  void expect(std::string_view word, const char* what) {
    const std::string_view t = expectAny(what);
    if (t != word) fail(what, "got '" + std::string(t) + "'");
  }
  double number(const char* what) {
    const std::string_view t = expectAny(what);
    double v = 0;
    if (!parse(t, v)) fail(what, "got '" + std::string(t) + "'");
    return v;
  }
  static bool parse(std::string_view t, double& v) {
    const char* end = t.data() + t.size();
    const char* begin = t.data();
    if (begin != end && *begin == '+') ++begin;
    const auto r = std::from_chars(begin, end, v);
    return r.ec == std::errc() && r.ptr == end && std::isfinite(v);
  }
  [[noreturn]] void fail(const std::string& what, const std::string& detail) const {
    throw InputError(source_, last_line_, "", "expected " + what + "; " + detail);
  }

  // Raw access to the following lines (the motion part): returns false at the end.
  bool readLine() {
    if (!std::getline(in_, text_)) return false;
    ++line_;
    last_line_ = line_;
    line_tokens_.clear();
    pos_ = 0;
    std::size_t i = 0;
    const std::string_view s(text_);
    while (i < s.size()) {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      std::size_t j = i;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j > i) line_tokens_.push_back(s.substr(i, j - i));
      i = j;
    }
    return true;
  }
  const std::vector<std::string_view>& lineTokens() const { return line_tokens_; }
  // Tokens of the current line not yet consumed by next().
  std::size_t remainingOnLine() const { return line_tokens_.size() - pos_; }
  long line() const { return line_; }
  const std::string& source() const { return source_; }

 private:
  std::istream& in_;
  std::string source_;
  std::string text_;
  std::vector<std::string_view> line_tokens_;
  std::size_t pos_ = 0;
  long line_ = 0;
  long last_line_ = 0;
};

// Where one file column goes: a coordinate index and the factor to SI units.
struct Column {
  int coordinate;
  double factor;
};

struct Parser {
  Tokens& tok;
  double scale;
  double radius;
  Skeleton skel;
  std::vector<Column> columns;  // in file order
  std::vector<Column> pending;  // of the joint being read, coordinate relative to its first

  // Reads "OFFSET x y z".
  Eigen::Vector3d offset(const std::string& joint) {
    tok.expect("OFFSET", ("OFFSET of " + joint).c_str());
    Eigen::Vector3d o;
    for (int k = 0; k < 3; ++k) o[k] = tok.number(("an OFFSET number of " + joint).c_str()) * scale;
    return o;
  }

  // Reads a joint's "{", OFFSET and CHANNELS after its name; adds its node. Returns the index.
  int openJoint(const std::string& name, int parent) {
    tok.expect("{", ("'{' after the name of " + name).c_str());
    Node node;
    node.name = name;
    node.parent = parent;
    node.offset = offset(name);
    tok.expect("CHANNELS", ("CHANNELS of " + name).c_str());
    const double count_value = tok.number(("the channel count of " + name).c_str());
    if (count_value != std::floor(count_value) || count_value < 0 || count_value > 6)
      tok.fail("a channel count of 0, 1, 3 or 6 for " + name, "got " + std::to_string(count_value));
    const int count = static_cast<int>(count_value);
    if (static_cast<int>(tok.remainingOnLine()) != count)
      tok.fail(std::to_string(count) + " channel names on the CHANNELS line of " + name,
               "found " + std::to_string(tok.remainingOnLine()));
    int position_axes[3] = {-1, -1, -1};  // file channel index of X/Y/Zposition
    std::vector<int> rotation_axes;        // axes in file order
    std::vector<int> rotation_channels;    // file channel index of each rotation
    for (int c = 0; c < count; ++c) {
      const std::string_view ch = tok.expectAny("a channel name");
      const bool pos = ch.size() == 9 && ch.substr(1) == "position";
      const bool rot = ch.size() == 9 && ch.substr(1) == "rotation";
      const int axis = (ch.empty() ? -1 : (ch[0] == 'X' || ch[0] == 'x') ? 0 : (ch[0] == 'Y' || ch[0] == 'y') ? 1 : (ch[0] == 'Z' || ch[0] == 'z') ? 2 : -1);
      if ((!pos && !rot) || axis < 0)
        tok.fail("a channel name (Xposition … Zrotation) for " + name, "got '" + std::string(ch) + "'");
      if (pos) {
        if (position_axes[axis] >= 0) tok.fail("each channel once for " + name, "repeated '" + std::string(ch) + "'");
        position_axes[axis] = c;
      } else {
        for (int a : rotation_axes)
          if (a == axis) tok.fail("each channel once for " + name, "repeated '" + std::string(ch) + "'");
        rotation_axes.push_back(axis);
        rotation_channels.push_back(c);
      }
    }
    const int positions = (position_axes[0] >= 0) + (position_axes[1] >= 0) + (position_axes[2] >= 0);
    const int rotations = static_cast<int>(rotation_axes.size());
    std::vector<Column> cols(static_cast<std::size_t>(count));
    const double deg = std::numbers::pi / 180.0;
    if (positions == 0 && rotations == 0) {
      node.joint.type = JointType::Fixed;
    } else if (positions == 0 && rotations == 1) {
      node.joint.type = JointType::Revolute;
      node.joint.axis = Eigen::Vector3d::Unit(rotation_axes[0]);
      cols[0] = {0, deg};
    } else if ((positions == 0 || positions == 3) && rotations == 3) {
      const char order_text[4] = {static_cast<char>('X' + rotation_axes[0]), static_cast<char>('X' + rotation_axes[1]),
                                  static_cast<char>('X' + rotation_axes[2]), 0};
      parseEulerOrder(order_text, node.joint.order);
      node.joint.type = positions == 3 ? JointType::Free : JointType::Spherical;
      const int first_angle = positions == 3 ? 3 : 0;
      for (int k = 0; k < 3; ++k) cols[static_cast<std::size_t>(rotation_channels[static_cast<std::size_t>(k)])] = {first_angle + k, deg};
      if (positions == 3)
        for (int a = 0; a < 3; ++a) cols[static_cast<std::size_t>(position_axes[a])] = {a, scale};
    } else {
      tok.fail("channels of " + name + ": none, 1 or 3 rotations, or 3 positions and 3 rotations",
               "got " + std::to_string(positions) + " positions and " + std::to_string(rotations) + " rotations");
    }
    int index = -1;
    try {
      index = skel.addNode(node);
    } catch (const InputError& e) {
      tok.fail("a valid joint " + name, e.expected());
    }
    const int first = skel.nodes()[static_cast<std::size_t>(index)].first_coordinate;
    for (Column& c : cols) columns.push_back({first + c.coordinate, c.factor});
    if (parent >= 0) addBone(parent, index);
    return index;
  }

  // The hierarchy after "ROOT name", with an explicit stack of open joints instead of one
  // recursion per level: any depth the memory holds is read (a file nested 10^5 deep is a
  // chain, not a stack overflow).
  void hierarchy(const std::string& root) {
    struct Open {
      int index;
      std::string name;
    };
    std::vector<Open> open{{openJoint(root, -1), root}};
    while (!open.empty()) {
      const int index = open.back().index;
      const std::string& name = open.back().name;
      const std::string_view t = tok.expectAny(("JOINT, End Site or '}' in " + name).c_str());
      if (t == "}") {
        open.pop_back();
      } else if (t == "JOINT") {
        std::string child(tok.expectAny("a joint name"));
        const int child_index = openJoint(child, index);
        open.push_back({child_index, std::move(child)});
      } else if (t == "End") {
        tok.expect("Site", "'Site' after 'End'");
        tok.expect("{", "'{' after End Site");
        Node end;
        end.name = name + "_end";
        end.parent = index;
        end.offset = offset(end.name);
        tok.expect("}", ("'}' closing the End Site of " + name).c_str());
        int end_index = -1;
        try {
          end_index = skel.addNode(end);
        } catch (const InputError& e) {
          tok.fail("a valid End Site of " + name, e.expected());
        }
        addBone(index, end_index);
      } else {
        tok.fail("JOINT, End Site or '}' in " + name, "got '" + std::string(t) + "'");
      }
    }
  }

  void addBone(int parent, int child) {
    Bone bone;
    bone.name = skel.nodes()[static_cast<std::size_t>(child)].name;
    bone.node = parent;
    bone.child = child;
    bone.end = skel.nodes()[static_cast<std::size_t>(child)].offset;
    bone.surface_radius = radius;
    skel.addBone(bone);
  }
};

// Bytes from the stream's position to its end, or 0 when it cannot seek (a pipe).
std::size_t remainingBytes(std::istream& in) {
  const std::istream::pos_type here = in.tellg();
  if (here == std::istream::pos_type(-1)) return 0;
  in.seekg(0, std::ios::end);
  const std::istream::pos_type end = in.tellg();
  in.seekg(here);
  if (end == std::istream::pos_type(-1) || !in) {
    in.clear();
    in.seekg(here);
    return 0;
  }
  return static_cast<std::size_t>(end - here);
}

}  // namespace

BvhMotion parseBvh(std::istream& in, const std::string& source, double scale, double bone_radius) {
  if (!(std::isfinite(scale) && scale > 0)) throw InputError(source, 0, "scale", "a finite length scale > 0 (metres per unit)");
  if (!(std::isfinite(bone_radius) && bone_radius >= 0)) throw InputError(source, 0, "radius", "a finite bone radius >= 0");
  Tokens tok(in, source);
  Parser p{tok, scale, bone_radius, {}, {}, {}};
  tok.expect("HIERARCHY", "'HIERARCHY' at the start of a BVH file");
  tok.expect("ROOT", "'ROOT' after HIERARCHY");
  const std::string root(tok.expectAny("the root joint name"));
  p.skel.name = root;
  p.hierarchy(root);
  const std::string_view motion = tok.expectAny("'MOTION' after the hierarchy");
  if (motion == "ROOT") tok.fail("a single ROOT", "a second ROOT begins here");
  if (motion != "MOTION") tok.fail("'MOTION' after the hierarchy", "got '" + std::string(motion) + "'");
  tok.expect("Frames:", "'Frames:'");
  const long frames_line = tok.line();
  const double frames = tok.number("the frame count after 'Frames:'");
  if (frames < 0 || frames != std::floor(frames) || frames > kMaxBvhFrames)
    tok.fail("a whole frame count from 0 to 1e9", "got " + std::to_string(frames));
  tok.expect("Frame", "'Frame Time:'");
  tok.expect("Time:", "'Frame Time:'");
  const double frame_time = tok.number("the frame time in seconds");
  if (!(frame_time > 0)) tok.fail("a frame time > 0 s", "got " + std::to_string(frame_time));
  if (tok.remainingOnLine() != 0) tok.fail("nothing after the frame time", "found more on the line");

  BvhMotion m;
  m.frame_time = frame_time;
  const std::size_t declared = static_cast<std::size_t>(frames);
  const std::size_t n = p.skel.coordinateCount();
  const std::size_t width = p.columns.size();
  // Memory follows the data, not the header: reserve no more frames than the rest of the file
  // can hold (each value takes at least two bytes, itself and a separator), then grow.
  const std::size_t room = width == 0 ? declared : std::min(declared, remainingBytes(in) / (2 * width) + 1);
  m.frames.reserve(room * n);
  std::size_t f = 0;
  while (f < declared) {
    if (!tok.readLine())
      throw InputError(source, frames_line, "Frames",
                       "expected " + std::to_string(declared) + " frames as declared; the file ends after " +
                           std::to_string(f) + " (line " + std::to_string(tok.line()) + ")");
    const auto& t = tok.lineTokens();
    if (t.empty()) continue;
    if (t.size() != width)
      throw InputError(source, tok.line(), "frame " + std::to_string(f + 1),
                       "expected " + std::to_string(width) + " channel values, got " + std::to_string(t.size()));
    m.frames.resize(m.frames.size() + n, 0.0);
    double* row = m.frames.data() + f * n;
    for (std::size_t c = 0; c < width; ++c) {
      double v = 0;
      if (!Tokens::parse(t[c], v))
        throw InputError(source, tok.line(), "frame " + std::to_string(f + 1) + " value " + std::to_string(c + 1),
                         "expected a finite number, got '" + std::string(t[c]) + "'");
      row[p.columns[c].coordinate] = v * p.columns[c].factor;
    }
    ++f;
  }
  m.frame_count = f;
  // Files in the wild (Boxing_Toes.bvh among them) carry more frame lines than they declare:
  // they are counted, not read, as other readers do; anything else there is an error.
  while (tok.readLine()) {
    const auto& t = tok.lineTokens();
    if (t.empty()) continue;
    double v = 0;
    bool frame = t.size() == width;
    for (std::size_t c = 0; frame && c < width; ++c) frame = Tokens::parse(t[c], v);
    if (!frame)
      throw InputError(source, tok.line(), "", "expected the end of the file after " + std::to_string(m.frame_count) + " frames");
    ++m.extra_frame_lines;
  }
  m.skeleton = std::move(p.skel);
  return m;
}

BvhMotion readBvh(const std::string& reference, double scale, double bone_radius) {
  const std::string path = resolveDataReference(reference);
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "a readable BVH file");
  return parseBvh(in, path, scale, bone_radius);
}

}  // namespace hriprox::io
