// Fuzzes the BVH joint-map reader and the mapping it drives: an accepted map applied to the
// first two frames of the real capture (Boxing_Toes.bvh from the data path onto gypsy18.yaml,
// both lengths choices) gives finite frames or an InputError.
#include <cmath>

#include "fuzz_support.hpp"
#include "hriprox/io/bvh.hpp"
#include "hriprox/io/bvh_mapping.hpp"
#include "hriprox/io/data_path.hpp"
#include "hriprox/io/model_file.hpp"

#ifndef HRIPROX_SOURCE_DIR
#define HRIPROX_SOURCE_DIR "."
#endif

namespace {

struct Inputs {
  hriprox::io::BvhMotion capture;
  hriprox::Skeleton model;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs x{hriprox::io::readBvh(hriprox::io::requireDataFile("bvh-assimp/Boxing_Toes.bvh")),
             hriprox::io::loadSkeleton(HRIPROX_SOURCE_DIR "/models/human/gypsy18.yaml")};
    x.capture.frame_count = 2;  // the mapping is per frame: two frames exercise it all
    x.capture.frames.resize(2 * x.capture.skeleton.coordinateCount());
    return x;
  }();
  return in;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Inputs& in = inputs();
  return hriprox::fuzz::guarded(data, size, [&](const std::string& text) {
    const hriprox::io::BvhMapping map = hriprox::io::parseBvhMapping(text, "<fuzz>");
    for (const auto lengths : {hriprox::io::SegmentLengths::Bvh, hriprox::io::SegmentLengths::Model}) {
      hriprox::io::MappingOptions options;
      options.lengths = lengths;
      const hriprox::io::MappedMotion m = hriprox::io::mapBvhToModel(in.capture, in.model, map, options);
      for (double v : m.frames)
        if (!std::isfinite(v)) std::abort();
    }
  });
}
