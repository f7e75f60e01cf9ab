// Fuzzes the joint-trajectory CSV reader against the PA-10 model's coordinates. The reader
// takes a path, so the bytes go through a private temporary file.
#include <unistd.h>

#include <fstream>

#include "fuzz_support.hpp"
#include "hriprox/io/model_file.hpp"
#include "hriprox/io/joint_csv.hpp"

#ifndef HRIPROX_SOURCE_DIR
#define HRIPROX_SOURCE_DIR "."
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hriprox::Skeleton pa10 = hriprox::io::loadSkeleton(HRIPROX_SOURCE_DIR "/models/robots/pa10.yaml");
  static const std::string path = "/tmp/hriprox_fuzz_joint_" + std::to_string(getpid()) + ".csv";
  return hriprox::fuzz::guarded(data, size, [&](const std::string& text) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    (void)hriprox::io::readJointCsv(path, pa10);
  });
}
