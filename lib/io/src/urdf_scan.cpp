#include "urdf_scan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "hriprox/error.hpp"

namespace hriprox::io::urdf_scan {
namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool endsName(char c) { return isSpace(c) || c == '/' || c == '>' || c == '='; }

// A position in the text that keeps its 1-based line as it moves forward.
class Cursor {
 public:
  explicit Cursor(std::string_view s) : s_(s) {}
  std::size_t pos() const { return i_; }
  long line() const { return line_; }
  void moveTo(std::size_t j) {
    j = std::min(j, s_.size());
    line_ += static_cast<long>(std::count(s_.begin() + static_cast<std::ptrdiff_t>(i_),
                                          s_.begin() + static_cast<std::ptrdiff_t>(j), '\n'));
    i_ = j;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
  long line_ = 1;
};

struct Joint {
  std::string_view name, parent, child;
  bool named = false, has_parent = false, has_child = false;
  long line = 0;
};

struct Open {
  std::string_view tag;
  int joint;  // index of the innermost open <joint> at or above this element, -1: none
};

struct Edge {
  std::string_view joint, parent;
  long line;
};

// Adds a closed joint to the tree, refusing a self-parent or a second parent of a link.
void addJoint(const Joint& j, std::map<std::string_view, Edge>& parent_of, const std::string& source) {
  if (!j.named || !j.has_parent || !j.has_child) return;  // left to urdfdom
  const std::string joint(j.name), child(j.child);
  if (j.parent == j.child)
    throw InputError(source, j.line, "joint '" + joint + "'", "a parent link other than its child '" + child + "'");
  const auto [at, fresh] = parent_of.emplace(j.child, Edge{j.name, j.parent, j.line});
  if (!fresh)
    throw InputError(source, j.line, "joint '" + joint + "'",
                     "one parent joint per link; link '" + child + "' is already the child of joint '" +
                         std::string(at->second.joint) + "' (line " + std::to_string(at->second.line) + ")");
}

// Each link is walked up once: a link met again on the current walk closes a loop.
void checkNoLoop(const std::map<std::string_view, Edge>& parent_of, const std::string& source) {
  std::map<std::string_view, int> walk_of;  // link -> the walk that visited it
  int walk = 0;
  for (const auto& entry : parent_of) {
    ++walk;
    std::string_view link = entry.first;
    for (;;) {
      const auto [seen, fresh] = walk_of.emplace(link, walk);
      if (!fresh) {
        if (seen->second == walk) {
          const Edge& e = parent_of.at(link);
          throw InputError(source, e.line, "joint '" + std::string(e.joint) + "'",
                           "a tree of joints; link '" + std::string(link) + "' is its own ancestor (a loop of joints)");
        }
        break;  // reached a part walked before: no loop there
      }
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      link = up->second.parent;
    }
  }
}

}  // namespace

ElementLines scan(std::string_view s, const std::string& source) {
  ElementLines lines;
  std::vector<Open> open;
  std::vector<Joint> joints;
  std::map<std::string_view, Edge> parent_of;
  Cursor at(s);
  const auto skipTo = [&](std::size_t from, std::string_view end) {
    const std::size_t e = s.find(end, from);
    if (e == std::string_view::npos) return false;
    at.moveTo(e + end.size());
    return true;
  };
  // An unterminated comment, CDATA section, declaration or processing instruction is refused:
  // stopping the scan instead would hand urdfdom a file whose joints were never checked, and
  // TinyXML takes "<?xml …>" without its '?' (a fuzzer found urdfdom leaking on one with a
  // self-parented joint behind it).
  const auto skipPast = [&](std::size_t from, std::string_view end, const char* what) {
    if (!skipTo(from, end)) throw InputError(source, at.line(), what, "one that ends with '" + std::string(end) + "'");
  };
  for (;;) {
    const std::size_t lt = s.find('<', at.pos());
    if (lt == std::string_view::npos) break;
    at.moveTo(lt);
    const std::string_view rest = s.substr(lt);
    if (rest.starts_with("<!--")) {
      skipPast(lt + 4, "-->", "<!-- comment");
      continue;
    }
    if (rest.starts_with("<![CDATA[")) {
      skipPast(lt + 9, "]]>", "<![CDATA[ section");
      continue;
    }
    if (rest.starts_with("<?")) {
      skipPast(lt + 2, "?>", "<? declaration");
      continue;
    }
    if (rest.starts_with("<!")) {
      skipPast(lt + 2, ">", "<! declaration");
      continue;
    }
    if (rest.starts_with("</")) {
      if (!open.empty()) {
        const Open closed = open.back();
        open.pop_back();
        if (closed.tag == "joint" && closed.joint >= 0) addJoint(joints[static_cast<std::size_t>(closed.joint)], parent_of, source);
      }
      if (!skipTo(lt + 2, ">")) break;
      continue;
    }
    // A start tag: its name, then attributes up to '>' or "/>".
    const long line = at.line();
    std::size_t i = lt + 1;
    while (i < s.size() && !endsName(s[i])) ++i;
    const std::string_view tag = s.substr(lt + 1, i - lt - 1);
    std::string_view name, link;
    bool has_name = false, has_link = false, ended = false, self_closing = false;
    while (i < s.size()) {
      while (i < s.size() && isSpace(s[i])) ++i;
      if (i >= s.size()) break;
      if (s[i] == '>') {
        ended = true;
        ++i;
        break;
      }
      if (s[i] == '/') {
        if (i + 1 < s.size() && s[i + 1] == '>') {
          ended = self_closing = true;
          i += 2;
          break;
        }
        ++i;
        continue;
      }
      const std::size_t k = i;
      while (i < s.size() && !endsName(s[i])) ++i;
      const std::string_view key = s.substr(k, i - k);
      while (i < s.size() && isSpace(s[i])) ++i;
      if (i >= s.size() || s[i] != '=') {
        if (i == k) ++i;  // a stray '=' or similar: step over it
        continue;
      }
      ++i;
      while (i < s.size() && isSpace(s[i])) ++i;
      if (i >= s.size()) break;
      std::string_view value;
      if (s[i] == '"' || s[i] == '\'') {
        const std::size_t close = s.find(s[i], i + 1);
        if (close == std::string_view::npos) {
          i = s.size();
          break;
        }
        value = s.substr(i + 1, close - i - 1);
        i = close + 1;
      } else {
        const std::size_t v = i;
        while (i < s.size() && !isSpace(s[i]) && s[i] != '>') ++i;
        value = s.substr(v, i - v);
      }
      if (key == "name" && !has_name) name = value, has_name = true;
      if (key == "link" && !has_link) link = value, has_link = true;
    }
    at.moveTo(i);
    if (!ended) break;  // the text ends inside a tag: urdfdom says so
    if (has_name) {
      auto* map = tag == "link" ? &lines.links : tag == "joint" ? &lines.joints : tag == "robot" ? &lines.robots : nullptr;
      if (map) map->emplace(std::string(name), line);
    }
    int joint = open.empty() ? -1 : open.back().joint;
    if ((tag == "parent" || tag == "child") && joint >= 0 && has_link) {
      Joint& j = joints[static_cast<std::size_t>(joint)];
      const bool parent = tag == "parent";
      if (!(parent ? j.has_parent : j.has_child)) (parent ? j.parent : j.child) = link;
      (parent ? j.has_parent : j.has_child) = true;
    }
    if (tag == "joint" && !self_closing) {
      joints.push_back({name, {}, {}, has_name, false, false, line});
      joint = static_cast<int>(joints.size() - 1);
    }
    if (!self_closing) {
      if (open.size() >= kMaxDepth)
        throw InputError(source, line, "<" + std::string(tag) + ">",
                         "elements nested at most " + std::to_string(kMaxDepth) + " deep");
      open.push_back({tag, tag == "joint" ? joint : (open.empty() ? -1 : open.back().joint)});
    }
  }
  checkNoLoop(parent_of, source);
  return lines;
}

namespace {

// The value of attribute `key` in the text of a tag's attributes (`key = "value"`), if any.
bool attribute(std::string_view attrs, std::string_view key, std::string_view& value) {
  for (std::size_t at = attrs.find(key); at != std::string_view::npos; at = attrs.find(key, at + 1)) {
    if (at > 0 && isWordChar(attrs[at - 1])) continue;
    std::size_t i = at + key.size();
    while (i < attrs.size() && isSpace(attrs[i])) ++i;
    if (i >= attrs.size() || attrs[i] != '=') continue;
    ++i;
    while (i < attrs.size() && isSpace(attrs[i])) ++i;
    if (i >= attrs.size() || (attrs[i] != '"' && attrs[i] != '\'')) continue;
    const std::size_t close = attrs.find_first_of("\"'", i + 1);
    if (close == std::string_view::npos) continue;
    value = attrs.substr(i + 1, close - i - 1);
    return true;
  }
  return false;
}

double number(std::string_view text) {
  try {
    return std::stod(std::string(text));
  } catch (const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

std::string capsulesAsCylinders(std::string_view xml) {
  constexpr std::string_view open_tag = "<capsule", close_tag = "</capsule";
  std::string out;
  out.reserve(xml.size());
  std::size_t from = 0;
  for (;;) {
    const std::size_t at = xml.find('<', from);
    if (at == std::string_view::npos) break;
    const std::string_view rest = xml.substr(at);
    const auto wordAfter = [&](std::size_t n) { return rest.size() > n && isWordChar(rest[n]); };
    if (rest.starts_with(open_tag) && !wordAfter(open_tag.size())) {
      const std::size_t gt = xml.find('>', at);
      if (gt == std::string_view::npos) break;
      const bool empty_element = gt > at && xml[gt - 1] == '/';
      const std::string_view attrs = xml.substr(at + open_tag.size(), gt - at - open_tag.size() - (empty_element ? 1 : 0));
      out.append(xml.substr(from, at - from));
      std::string_view r, l;
      if (attribute(attrs, "radius", r) && attribute(attrs, "length", l)) {
        const double rv = number(r), lv = number(l);
        std::ostringstream cyl;
        cyl.precision(17);
        cyl << "<cylinder radius=\"" << rv << "\" length=\"" << (lv > 0 ? -lv : lv) << "\"" << (empty_element ? "/" : "") << ">";
        out += cyl.str();
      } else {
        out.append("<cylinder").append(attrs).append(empty_element ? "/>" : ">");
      }
      from = gt + 1;
      continue;
    }
    if (rest.starts_with(close_tag)) {
      std::size_t i = close_tag.size();
      while (i < rest.size() && isSpace(rest[i])) ++i;
      if (i < rest.size() && rest[i] == '>') {
        out.append(xml.substr(from, at - from)).append("</cylinder>");
        from = at + i + 1;
        continue;
      }
    }
    out.append(xml.substr(from, at + 1 - from));
    from = at + 1;
  }
  out.append(xml.substr(from));
  return out;
}

}  // namespace hriprox::io::urdf_scan
