# Script of the install_consumer test (cmake -P): installs the already-built hriprox tree into
# a fresh prefix, then configures, builds and runs tests/consumer against that prefix only.
# Inputs: HRIPROX_BUILD_DIR, CONSUMER_SOURCE, WORK_DIR, GENERATOR, CXX_COMPILER, CXX_FLAGS,
# BUILD_TYPE.
cmake_minimum_required(VERSION 3.25)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install_consumer: ${what} failed (${rc})\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})

run_step("cmake --install" ${CMAKE_COMMAND} --install ${HRIPROX_BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/include/hriprox/signed_distance.hpp)
  message(FATAL_ERROR "install_consumer: headers missing under ${prefix}/include")
endif()

# Only the fresh prefix may satisfy find_package(hriprox): no package registry, no build tree.
run_step("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${WORK_DIR}/build
  -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
string(FIND "${step_output}" "hriprox package: ${prefix}/" at)
if(at EQUAL -1)
  message(FATAL_ERROR "install_consumer: hriprox was not found in ${prefix}:\n${step_output}")
endif()

run_step("building the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_step("running the consumer" ${WORK_DIR}/build/hriprox_consumer)
message(STATUS "${step_output}")
# The installed conformance suite on the consumer's own backend: every test must run and pass.
if(NOT EXISTS ${WORK_DIR}/build/hriprox_consumer_conformance)
  message(FATAL_ERROR "install_consumer: the installed package does not provide hriprox::testing")
endif()
run_step("running the conformance suite on the consumer's backend" ${WORK_DIR}/build/hriprox_consumer_conformance)
string(REGEX MATCH "\\[  PASSED  \\] [0-9]+ tests" passed "${step_output}")
if(NOT passed OR passed MATCHES " 0 tests")
  message(FATAL_ERROR "install_consumer: the conformance suite ran no test:\n${step_output}")
endif()
message(STATUS "conformance suite on the consumer's backend: ${passed}")
# The OMPL part exists when hriprox was built with hriprox::ompl.
if(EXISTS ${WORK_DIR}/build/hriprox_consumer_ompl)
  run_step("running the OMPL consumer" ${WORK_DIR}/build/hriprox_consumer_ompl)
  message(STATUS "${step_output}")
elseif(EXISTS ${HRIPROX_BUILD_DIR}/lib/ompl/libhriprox_ompl.a)
  message(FATAL_ERROR "install_consumer: hriprox::ompl was built but the installed package does not provide it")
endif()
