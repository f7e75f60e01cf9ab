// Real data files of the tests (motion capture, meshes, robots), found through the data search
// path of hriprox/io/data_path.hpp: $HRIPROX_DATA_DIR, ../shared/data, Debian packages.
// Boxing_Toes.bvh is in Debian's assimp-testmodels (tools/dev installs it): tests use it
// without condition. The PA-10 meshes and the Panda are in no Debian package: their tests
// skip, saying what is missing and where it comes from, when the data is absent, and fail
// instead when HRIPROX_REQUIRE_DATA=1 (as .ci/run sets it).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <string_view>

#include "hriprox/io/data_path.hpp"

namespace hriprox::testing {

// The file's path on the search path; when absent, the relative name itself, so that the
// reader's error names it.
inline std::string dataPath(std::string_view relative) {
  return io::findDataFile(relative).value_or(std::string(relative));
}

inline bool dataRequired() {
  const char* v = std::getenv("HRIPROX_REQUIRE_DATA");
  return v && std::string_view(v) == "1";
}

}  // namespace hriprox::testing

// Declares `const std::string var`, the path of `relative`, or skips the test (fails it
// under HRIPROX_REQUIRE_DATA=1) with the message of io::missingDataMessage.
#define HRIPROX_DATA_OR_SKIP(var, relative)                                                   \
  const std::string var = ::hriprox::testing::dataPath(relative);                            \
  if (!::hriprox::io::findDataFile(relative)) {                                               \
    if (::hriprox::testing::dataRequired())                                                   \
      FAIL() << "HRIPROX_REQUIRE_DATA=1: " << ::hriprox::io::missingDataMessage(relative);    \
    GTEST_SKIP() << ::hriprox::io::missingDataMessage(relative);                              \
  }
