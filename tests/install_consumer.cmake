# install_consumer: `cmake --install` of this build into a temporary prefix, then a tiny
# project (tests/consumer) that does find_package(hriprox), links hriprox::core,
# hriprox::analytic, hriprox::backends and hriprox::io, and runs the installed conformance
# suite (hriprox::testing) on a backend of its own, is configured, built and run against it.
# Installs the already-built tree; nothing of hriprox is rebuilt.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DHRIPROX_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    -DBUILD_TYPE=$<IF:$<CONFIG:>,Release,$<CONFIG>>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300 LABELS packaging)
