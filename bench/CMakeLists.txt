# One Google Benchmark binary, hriprox_bench, so that every backend is measured in one run and
# the README can quote ratios. One file per topic (bench/*_bench.cpp).
find_package(benchmark REQUIRED)
file(GLOB _bench_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hriprox_bench ${_bench_src})
target_link_libraries(hriprox_bench PRIVATE hriprox::backends hriprox::io hriprox::testing benchmark::benchmark benchmark::benchmark_main)
target_include_directories(hriprox_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(hriprox_bench PRIVATE HRIPROX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HRIPROX_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
hriprox_warnings(hriprox_bench)
