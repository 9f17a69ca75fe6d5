# dem: the DEM engine (paper Sec. II). Links nothing but the standard library (no YAML, no Ceres);
# includes read "dem/...".
add_library(dem STATIC
  checkpoint.cc
  contact_geometry.cc
  contact_list.cc
  contact_model.cc
  integrator.cc
  measurements.cc
  neighbor_search.cc
  particle_file.cc
  simd.cc
  spatial_sort.cc
  stability.cc
  team_plan.cc
  thread_team.cc
  world.cc)
target_include_directories(dem PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(dem PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(dem PUBLIC Threads::Threads)
ratchet_warnings(dem)
# No fused multiply-add anywhere in the engine: GCC contracts a * b + c by default in C++ (even
# with -std=c++20) wherever FMA is enabled, which the AVX2 kernel's target does not, but
# -march=native (RATCHET_NATIVE) would. The scalar and AVX2 kernels give the same numbers only
# without contraction (simd.h, docs/engine.md "SIMD").
target_compile_options(dem PRIVATE -ffp-contract=off)
