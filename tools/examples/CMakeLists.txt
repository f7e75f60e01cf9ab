# Example programs that use hriprox as a planner would. Built only with the OMPL adapter.
if(NOT TARGET hriprox_ompl)
  return()
endif()
add_executable(plan_pa10 plan_pa10.cpp)
target_link_libraries(plan_pa10 PRIVATE hriprox::ompl hriprox::backends hriprox::io)
target_compile_definitions(plan_pa10 PRIVATE HRIPROX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hriprox_warnings(plan_pa10)

add_executable(plan_fast_pa10 plan_fast_pa10.cpp)
target_link_libraries(plan_fast_pa10 PRIVATE hriprox::ompl hriprox::backends hriprox::io)
target_compile_definitions(plan_fast_pa10 PRIVATE HRIPROX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hriprox_warnings(plan_fast_pa10)
