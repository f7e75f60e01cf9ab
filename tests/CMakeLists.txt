# GoogleTest suites: one executable per tests/<area>/*_test.cpp, all linked against every
# hriprox target of this build. Tests find the shared data at ../shared/data relative to the
# repository root (HRIPROX_SHARED_DATA) and this repository's files at HRIPROX_SOURCE_DIR.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(hriprox_test_support INTERFACE)
target_link_libraries(hriprox_test_support INTERFACE hriprox::backends hriprox::io hriprox::testing GTest::gtest GTest::gtest_main)
foreach(_opt ompl)
  if(TARGET hriprox_${_opt})
    target_link_libraries(hriprox_test_support INTERFACE hriprox::${_opt})
  endif()
endforeach()
target_include_directories(hriprox_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hriprox_test_support INTERFACE
  HRIPROX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HRIPROX_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  HRIPROX_BINARY_DIR="${PROJECT_BINARY_DIR}")

file(GLOB_RECURSE _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(_t ${_tests})
  get_filename_component(_name ${_t} NAME_WE)
  add_executable(${_name} ${_t})
  target_link_libraries(${_name} PRIVATE hriprox_test_support)
  hriprox_warnings(${_name})
  gtest_discover_tests(${_name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The planning example on the speed-scale objective: exit 0 when it finds a valid path faster
# under the monitor than the straight swing (tools/examples/plan_fast_pa10.cpp).
if(TARGET plan_fast_pa10)
  add_test(NAME plan_fast_pa10_example COMMAND plan_fast_pa10 --iterations 600)
  set_tests_properties(plan_fast_pa10_example PROPERTIES TIMEOUT 120)
endif()

# Tests that are not GoogleTest executables (scripts, the installed-package consumer).
file(GLOB _cmake_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(_c ${_cmake_tests})
  include(${_c})
endforeach()

# The Python module's pytest suites (tests/python), when the module is built.
if(TARGET hriprox_python)
  add_subdirectory(python)
endif()
