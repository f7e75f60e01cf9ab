# hriprox::testing — for testing distance code against hriprox's references: the backend
# conformance suite (GoogleTest, header only: backend_conformance.hpp), the peer cases, random
# and degenerate scene generators, and the exact reference cases with their rational
# reference (GMP's C++ interface, Debian libgmp-dev). Both are public dependencies: the
# installed package finds them again (cmake/hriproxConfig.cmake.in).
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HRIPROX_GMPXX REQUIRED IMPORTED_TARGET gmpxx)
hriprox_library(testing ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hriprox_testing PUBLIC hriprox::core GTest::gtest PkgConfig::HRIPROX_GMPXX)
