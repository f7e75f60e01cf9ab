// Volumes of the PA-10 links and of each representation the backends use (model capsules,
// sphere sets covering them) against the real volumes of the link meshes, shared by
// `hriprox volumes` and `hriprox compare`.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hriprox/geometry.hpp"
#include "hriprox/volume/link_volumes.hpp"
#include "hriprox/volume/pa10_links.hpp"

namespace hriprox::cli {

struct RobotLinkReport {
  volume::Pa10Link link;
  std::string mesh_path;
  volume::LinkVolumes fit;  // real volume and the shapes fitted to the mesh (mesh frame, m)
  Capsule model_capsule;     // the robot model's bone with its surface radius (node frame)
  Capsule fitted_capsule;    // the fitted model's bone (RobotVolumeOptions::fitted; node frame)
  // Union volume (m³) of the spheres a Bullet backend puts on the model capsule, by backend
  // name: every Bullet sphere-set backend of the registry ("bullet", "bullet_2380", "bullet_1886").
  std::map<std::string, volume::SphereUnionVolume> sphere_sets;
};

struct RobotVolumeOptions {
  std::string robot;   // model file whose bones give the axes (pa10_bone_bound.yaml or compatible: the bone names of kPa10Links)
  std::string meshes;  // directory with BASE.stl, J1.stl, …, J7.stl
  std::string fitted;  // model file with the bones fitted to the meshes (pa10.yaml); "" for none
  bool fits = true;    // fit SSLs, spheres and coverings (false: real volumes and models only)
};

// Throws InputError naming the file when a mesh or the model cannot be read or a bone is
// missing.
std::vector<RobotLinkReport> analysePa10(const RobotVolumeOptions& options);

// Default paths: the source tree's models/robots/pa10.yaml (the bones fitted to the meshes, the
// model the tools use), models/robots/pa10_bone_bound.yaml (bones from origin to next joint) and
// ../shared/data's meshes.
std::string defaultRobotModel();
std::string defaultBoneBoundRobotModel();
std::string defaultMeshDir();
// Why the default mesh directory is absent (io::missingDataMessage: where it was looked for and
// where it comes from); empty when it is there.
std::string missingDefaultMeshes();

inline double cm3(double m3) { return m3 * 1e6; }

}  // namespace hriprox::cli
