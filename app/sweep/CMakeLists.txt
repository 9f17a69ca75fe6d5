# ratchet_sweep: sweep definitions (docs/sweeps.md) and the runner: members in parallel on
# threads, and over MPI ranks when built with RATCHET_MPI.
add_library(ratchet_sweep definition.cc sweep.cc mpi.cc)
target_include_directories(ratchet_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ratchet_sweep PUBLIC ratchet_run ratchet_formats ratchet_io dem_biaxial)
ratchet_warnings(ratchet_sweep)
if(RATCHET_MPI)
  target_link_libraries(ratchet_sweep PRIVATE MPI::MPI_CXX)
  set_source_files_properties(mpi.cc PROPERTIES COMPILE_DEFINITIONS RATCHET_WITH_MPI)
endif()
