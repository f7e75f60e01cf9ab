# hriprox::core — geometry, distance kernels, skeletons, kinematics, estimators, the backend
# interface and the safety monitor. Depends on Eigen only, so a planner can embed it.
hriprox_library(core ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hriprox_core PUBLIC Eigen3::Eigen)
# internal/ is not installed: what only the build tree's tools and tests use (the PA-10 links
# of the paper's Table 1, hriprox/volume/pa10_links.hpp).
target_include_directories(hriprox_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>)

# hriprox::io — the file readers (YAML models and scenarios, BVH, URDF, CSV, meshes).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/CMakeLists.txt)
  add_subdirectory(io)
endif()

# hriprox::ompl — the OMPL state-validity checker over the proximity service (needs OMPL).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ompl/CMakeLists.txt)
  add_subdirectory(ompl)
endif()

# The core's SIMD loops: no FMA contraction, so that the AVX-512, AVX2 and SSE2 paths round
# alike and a result does not depend on the machine (simd.hpp).
set_source_files_properties(src/simd_kernels.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

# hriprox::testing — the backend conformance suite and exact reference cases (GoogleTest, GMP).
if(HRIPROX_WITH_TESTING AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/testing/CMakeLists.txt)
  add_subdirectory(testing)
endif()
