# hriprox::analytic — the analytic SSL backend: a SIMD batch kernel (run-time dispatched
# AVX-512 / AVX2 / SSE2) with lower-bound pruning, and the exact scalar routine for witnesses.
hriprox_library(analytic ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hriprox_analytic PUBLIC hriprox::core)
# The batch kernel and the capsule set are internal (internal/, not installed): the build
# tree's tests, benchmarks and Python module reach them, an installed package does not.
target_include_directories(hriprox_analytic PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>)
# The kernel's lane loops are branch-free only if GCC may ignore errno (sqrt) and FP traps
# (selects that evaluate both sides); no other file needs or gets these flags. The instruction
# sets are chosen per function inside the file, never for the whole target
# (hriprox_simd.hpp and the target_clones attributes in batch_kernel.cpp).
set_source_files_properties(src/batch_kernel.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
