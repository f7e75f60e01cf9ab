# Helpers shared by every hriprox target.

# Warnings on and clean: every target builds without a warning.
function(hriprox_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# A library target hriprox_<name>, exported as hriprox::<name>, whose public headers live in
# <dir>/include and whose sources are every .cpp under <dir>/src.
function(hriprox_library name dir)
  file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${dir}/src/*.cpp)
  add_library(hriprox_${name} ${_src})
  add_library(hriprox::${name} ALIAS hriprox_${name})
  set_target_properties(hriprox_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME hriprox_${name})
  target_include_directories(hriprox_${name} PUBLIC
    $<BUILD_INTERFACE:${dir}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(hriprox_${name} PUBLIC cxx_std_20)
  hriprox_warnings(hriprox_${name})
  install(TARGETS hriprox_${name} EXPORT hriproxTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
