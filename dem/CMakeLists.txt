# dem: the DEM engine (paper Sec. II). Links nothing but the standard library (no YAML, no Ceres);
# includes read "dem/...".
add_library(dem STATIC
  checkpoint.cc
  contact_geometry.cc
  contact_list.cc
  contact_model.cc
  force_gather.cc
  integrator.cc
  measurements.cc
  neighbor_search.cc
  particle_file.cc
  spatial_sort.cc
  stability.cc
  thread_team.cc
  world.cc)
target_include_directories(dem PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(dem PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(dem PUBLIC Threads::Threads)
ratchet_warnings(dem)
