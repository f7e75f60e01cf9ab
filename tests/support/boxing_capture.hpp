// The real motion capture the dynamics tests run on: Boxing_Toes.bvh (100 fps, data path)
// mapped onto the gypsy18 human with models/bvh/boxing_toes.yaml, read once per executable.
#pragma once

#include <filesystem>
#include <string>

#include "hriprox/io/bvh.hpp"
#include "hriprox/io/bvh_mapping.hpp"
#include "hriprox/io/model_file.hpp"
#include "support/data_files.hpp"

namespace hriprox::testing {

inline const std::string kBoxingToesBvh = dataPath("bvh-assimp/Boxing_Toes.bvh");
inline const std::string kBoxingToesMap = std::string(HRIPROX_SOURCE_DIR) + "/models/bvh/boxing_toes.yaml";
inline const std::string kGypsy18 = std::string(HRIPROX_SOURCE_DIR) + "/models/human/gypsy18.yaml";

inline bool haveBoxingToes() {
  return std::filesystem::exists(kBoxingToesBvh) && std::filesystem::exists(kBoxingToesMap);
}

inline const io::MappedMotion& boxingToesOnGypsy18() {
  static const io::MappedMotion m =
      io::mapBvhToModel(io::readBvh(kBoxingToesBvh), io::loadSkeleton(kGypsy18), io::readBvhMapping(kBoxingToesMap));
  return m;
}

}  // namespace hriprox::testing
