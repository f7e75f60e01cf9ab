// Fuzzes the URDF reader (urdfdom underneath): accepted robots have finite offsets and radii.
// The inputs are small in-memory files (tests/fuzz/seeds/fuzz_urdf) whose meshes do not
// exist, so a mesh reference costs one failed lookup, not a read of the disk and assimp.
#include "fuzz_support.hpp"
#include "hriprox/io/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hriprox::fuzz::guarded(data, size, [](const std::string& text) {
    hriprox::io::UrdfOptions options;
    options.warn = [](const std::string&) {};
    const hriprox::Skeleton s = hriprox::io::parseUrdf(text, "<fuzz>", options);
    for (const auto& n : s.nodes())
      if (!n.offset.allFinite()) std::abort();
    for (const auto& b : s.bones())
      if (!(b.surface_radius >= 0.0)) std::abort();
  });
}
