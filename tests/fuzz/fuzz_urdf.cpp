// Fuzzes the URDF reader (urdfdom underneath): accepted robots have finite offsets and radii.
// The inputs are small in-memory files (tests/fuzz/seeds/fuzz_urdf) whose meshes do not
// exist, so a mesh reference costs one failed lookup, not a read of the disk and assimp.
// Bones are bone-bound (UrdfOptions::bone_bound): every geometry element is still read into
// balls and checked, but the minimum-volume fit (tens of milliseconds a link under the
// sanitizers) is the fitter's business, not the reader's, and would cap the run at ~200
// inputs a second.
#include "fuzz_support.hpp"
#include "hriprox/io/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hriprox::fuzz::guarded(data, size, [](const std::string& text) {
    hriprox::io::UrdfOptions options;
    options.warn = [](const std::string&) {};
    options.bone_bound = true;
    const hriprox::Skeleton s = hriprox::io::parseUrdf(text, "<fuzz>", options);
    for (const auto& n : s.nodes())
      if (!n.offset.allFinite()) std::abort();
    for (const auto& b : s.bones())
      if (!(b.surface_radius >= 0.0)) std::abort();
  });
}
