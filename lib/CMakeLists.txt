# hriprox::core — geometry, distance kernels, skeletons, kinematics, estimators, the backend
# interface and the safety monitor. Depends on Eigen only, so a planner can embed it.
hriprox_library(core ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hriprox_core PUBLIC Eigen3::Eigen)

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
