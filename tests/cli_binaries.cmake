# The command-line tests run the built `hriprox` binary: build it first.
foreach(_t distance_cli_test distance_check_test)
  if(TARGET ${_t} AND TARGET hriprox)
    add_dependencies(${_t} hriprox)
  endif()
endforeach()
