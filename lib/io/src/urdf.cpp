#include "hriprox/io/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>

#include "hriprox/error.hpp"
#include "hriprox/io/mesh.hpp"
#include "urdf_scan.hpp"

namespace hriprox::io {
namespace {

// Collects urdfdom's console messages during one parse so that a failure can say why.
class CaptureLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

// Geometry of a link for the radius fit: points (the hull's vertices or a fine conservative
// polygon) and spheres (centre, radius), all in the link frame.
struct LinkGeometry {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::pair<Eigen::Vector3d, double>> spheres;
  bool empty() const { return points.empty() && spheres.empty(); }
};

std::string resolveUri(const std::string& uri, const std::string& urdf_path, const UrdfOptions& options) {
  namespace fs = std::filesystem;
  const std::string package = "package://";
  if (uri.rfind(package, 0) == 0) {
    const std::string rest = uri.substr(package.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (const auto& [pkg, dir] : options.packages)
      if (pkg == name) return (fs::path(dir) / inside).string();
    for (const std::string& dir : options.package_paths) {
      const fs::path candidate = fs::path(dir) / name / inside;
      if (fs::exists(candidate)) return candidate.string();
    }
    return {};
  }
  const std::string file = "file://";
  std::string path = uri.rfind(file, 0) == 0 ? uri.substr(file.size()) : uri;
  if (fs::path(path).is_relative()) path = (fs::path(urdf_path).parent_path() / path).string();
  return path;
}

void addGeometry(const urdf::Geometry& g, const Eigen::Isometry3d& origin, LinkGeometry& out,
                 const std::string& urdf_path, const UrdfOptions& options, const std::function<void(const std::string&)>& warn,
                 const std::string& link) {
  switch (g.type) {
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      out.spheres.emplace_back(origin.translation(), s.radius);
      break;
    }
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      for (int i = 0; i < 8; ++i)
        out.points.push_back(origin * Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * b.dim.x, (i & 2 ? 0.5 : -0.5) * b.dim.y,
                                                      (i & 4 ? 0.5 : -0.5) * b.dim.z));
      break;
    }
    case urdf::Geometry::CYLINDER: {
      // The rims as a polygon circumscribing the circle: the distance to a segment is convex, so
      // the polygon's corners bound it from above.
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      if (c.length < 0) {  // a capsule (see capsulesAsCylinders): two spheres bound its distance
        for (double z : {0.5 * c.length, -0.5 * c.length})
          out.spheres.emplace_back(origin * Eigen::Vector3d(0, 0, z), c.radius);
        break;
      }
      constexpr int kSides = 64;
      const double r = c.radius / std::cos(std::numbers::pi / kSides);
      for (int i = 0; i < kSides; ++i) {
        const double a = 2 * std::numbers::pi * i / kSides;
        for (double z : {-0.5 * c.length, 0.5 * c.length})
          out.points.push_back(origin * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
      }
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const std::string path = resolveUri(m.filename, urdf_path, options);
      if (path.empty()) {
        warn(urdf_path + ": link '" + link + "': cannot resolve '" + m.filename +
             "' (add a package directory); its geometry is ignored");
        return;
      }
      try {
        const volumes::TriangleMesh mesh = readMesh(path);
        const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
        for (const Eigen::Vector3d& v : mesh.vertices) out.points.push_back(origin * v.cwiseProduct(scale));
      } catch (const InputError& e) {
        warn(urdf_path + ": link '" + link + "': " + e.what() + "; its geometry is ignored");
      }
      break;
    }
  }
}

double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& b) {
  const double len2 = b.squaredNorm();
  const double t = len2 > 0 ? std::clamp(p.dot(b) / len2, 0.0, 1.0) : 0.0;
  return (p - t * b).norm();
}

// For each node, its child with the most descendants (the first of equals), -1 for a leaf; in
// one pass over the nodes, which are in topological order.
std::vector<int> mainChildren(const Skeleton& skel) {
  const std::size_t count = skel.nodes().size();
  std::vector<int> descendants(count, 0), best_child(count, -1);
  for (std::size_t i = count; i-- > 1;)
    descendants[static_cast<std::size_t>(skel.nodes()[i].parent)] += 1 + descendants[i];
  for (std::size_t k = 1; k < count; ++k) {
    int& best = best_child[static_cast<std::size_t>(skel.nodes()[k].parent)];
    if (best < 0 || descendants[k] > descendants[static_cast<std::size_t>(best)]) best = static_cast<int>(k);
  }
  return best_child;
}

}  // namespace

Skeleton parseUrdf(const std::string& xml, const std::string& source, const UrdfOptions& options) {
  const std::function<void(const std::string&)> warn =
      options.warn ? options.warn : [](const std::string& m) { std::cerr << "warning: " << m << '\n'; };
  // Nesting and joint-tree checks, and each element's line, in one pass before urdfdom.
  const urdf_scan::ElementLines lines = urdf_scan::scan(xml, source);
  const auto lineOfElement = [&](const std::string& tag, const std::string& name) {
    return urdf_scan::ElementLines::find(tag == "link" ? lines.links : tag == "joint" ? lines.joints : lines.robots, name);
  };
  urdf::ModelInterfaceSharedPtr model;
  {
    static std::mutex log_mutex;  // console_bridge's handler is process-wide
    const std::lock_guard<std::mutex> lock(log_mutex);
    CaptureLog capture;
    console_bridge::useOutputHandler(&capture);
    try {
      model = urdf::parseURDF(urdf_scan::capsulesAsCylinders(xml));
    } catch (const std::exception& e) {
      capture.messages += e.what();
      model.reset();
    }
    console_bridge::restorePreviousOutputHandler();
    if (!model)
      throw InputError(source, 0, "", "a valid URDF robot (urdfdom: " +
                                           (capture.messages.empty() ? std::string("no robot parsed") : capture.messages) + ")");
  }
  if (model->joints_.empty())
    throw InputError(source, lineOfElement("robot", model->getName()), "robot",
                     "a URDF with at least one joint (this robot has one link and no joints)");

  Skeleton skel;
  skel.name = model->getName();
  // Depth-first from the root; children in file order (urdfdom keeps them in name order).
  std::vector<urdf::LinkConstSharedPtr> order;
  std::vector<urdf::LinkConstSharedPtr> stack{model->getRoot()};
  std::map<std::string, long> link_line;
  for (const auto& [name, link] : model->links_) link_line[name] = lineOfElement("link", name);
  const auto filePosition = [&](const urdf::LinkConstSharedPtr& l) { return link_line[l->name]; };
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    order.push_back(link);
    std::vector<urdf::LinkSharedPtr> children = link->child_links;
    std::stable_sort(children.begin(), children.end(),
                     [&](const auto& a, const auto& b) { return filePosition(a) < filePosition(b); });
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }

  for (const auto& link : order) {
    Node node;
    node.name = link->name;
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (joint) {
      const long line = lineOfElement("joint", joint->name);
      node.parent = skel.findNode(joint->parent_link_name);
      const Eigen::Isometry3d origin = toIsometry(joint->parent_to_joint_origin_transform);
      node.offset = origin.translation();
      node.rotation = origin.linear();
      node.joint_name = joint->name;
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      switch (joint->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: node.joint.type = JointType::Revolute; break;
        case urdf::Joint::PRISMATIC: node.joint.type = JointType::Prismatic; break;
        case urdf::Joint::FIXED: node.joint.type = JointType::Fixed; break;
        default:
          throw InputError(source, line, "joint " + joint->name,
                           "a revolute, continuous, prismatic or fixed joint (floating and planar joints are not supported)");
      }
      if (node.joint.type != JointType::Fixed) {
        if (!(axis.norm() > 1e-12)) throw InputError(source, line, "joint " + joint->name + " axis", "a non-zero axis");
        node.joint.axis = axis.normalized();
      }
      if (joint->mimic && node.joint.type != JointType::Fixed) {
        const int master = skel.findCoordinate(joint->mimic->joint_name);
        switch (options.mimic) {
          case MimicPolicy::Refuse:
            throw InputError(source, line, "joint " + joint->name + " mimic",
                             "no mimic joints (MimicPolicy::Refuse); it mimics '" + joint->mimic->joint_name + "'");
          case MimicPolicy::Independent:
            warn(source + ": joint '" + joint->name + "' mimics '" + joint->mimic->joint_name + "'; it gets its own coordinate");
            break;
          case MimicPolicy::Follow:
            if (master < 0)
              throw InputError(source, line, "joint " + joint->name + " mimic",
                               "a mimicked joint with a coordinate that comes earlier in the tree, got '" +
                                   joint->mimic->joint_name + "'");
            node.mimic = {master, joint->mimic->multiplier, joint->mimic->offset};
            break;
        }
      }
    }
    int index = -1;
    try {
      index = skel.addNode(node);
    } catch (const InputError& e) {
      throw InputError(source, link_line[link->name], "link " + link->name, e.expected());
    }
    const Node& added = skel.nodes()[static_cast<std::size_t>(index)];
    if (joint && joint->limits && ownCoordinateCount(added) == 1 && joint->type != urdf::Joint::CONTINUOUS) {
      Coordinate& c = skel.coordinates()[static_cast<std::size_t>(added.first_coordinate)];
      if (joint->limits->lower < joint->limits->upper) {
        c.lower = joint->limits->lower;
        c.upper = joint->limits->upper;
      }
    }
  }

  // One bone per link: to the child with the most descendants (the arm goes on, a gripper's
  // finger does not), or along the geometry for a leaf.
  const std::size_t count = skel.nodes().size();
  const std::vector<int> main_child = mainChildren(skel);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& link = order[i];
    LinkGeometry geometry;
    for (const auto& c : link->collision_array)
      if (c && c->geometry) addGeometry(*c->geometry, toIsometry(c->origin), geometry, source, options, warn, link->name);
    if (geometry.empty() && !link->collision_array.empty())
      warn(source + ": link '" + link->name + "': no usable collision geometry");
    if (geometry.empty())
      for (const auto& v : link->visual_array)
        if (v && v->geometry) addGeometry(*v->geometry, toIsometry(v->origin), geometry, source, options, warn, link->name);
    Bone bone;
    bone.name = link->name;
    bone.node = static_cast<int>(i);
    const int child = main_child[i];
    if (child >= 0) {
      bone.child = child;
      bone.end = skel.nodes()[static_cast<std::size_t>(child)].offset;
    } else {
      // Leaf: to the geometry's point farthest from the origin.
      double far = 0;
      for (const auto& p : geometry.points)
        if (p.norm() > far) far = p.norm(), bone.end = p;
      for (const auto& [c, r] : geometry.spheres)
        if (c.norm() > far) far = c.norm(), bone.end = c;
    }
    if (geometry.empty()) {
      if (link->collision_array.empty() && link->visual_array.empty() && child < 0 && skel.nodes()[i].parent >= 0) {
        // A frame without geometry at the end of the tree (a tool centre point): no volume.
        bone.surface_radius = 0;
      } else {
        std::ostringstream radius;
        radius << options.default_surface_radius;
        warn(source + ": link '" + link->name + "' has no geometry; surface radius set to the default " + radius.str() + " m");
        bone.surface_radius = options.default_surface_radius;
      }
    } else {
      double r = 0;
      for (const auto& p : geometry.points) r = std::max(r, segmentDistance(p, bone.end));
      for (const auto& [c, radius] : geometry.spheres) r = std::max(r, segmentDistance(c, bone.end) + radius);
      bone.surface_radius = r;
    }
    skel.addBone(bone);
  }
  return skel;
}

Skeleton readUrdf(const std::string& path, const UrdfOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "a readable URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseUrdf(text.str(), path, options);
}

}  // namespace hriprox::io
