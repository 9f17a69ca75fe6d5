# The program `ratchet`: main(), the subcommand registry, and one cmd_<name>.cc per subcommand
# that parses its flags and calls the layer that does the work. The built-in demo sweep is
# data/sweeps/demo.yaml, embedded at build time.
file(READ ${PROJECT_SOURCE_DIR}/data/sweeps/demo.yaml RATCHET_DEMO_SWEEP)
configure_file(demo_sweep.cc.in ${CMAKE_CURRENT_BINARY_DIR}/demo_sweep.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/data/sweeps/demo.yaml)
add_executable(ratchet
  main.cc
  registry.cc
  cmd_demo.cc
  ${CMAKE_CURRENT_BINARY_DIR}/demo_sweep.cc
  cmd_simulate.cc
  cmd_sweep.cc
  cmd_study.cc
  cmd_fit.cc
  cmd_calibrate.cc
  cmd_lab.cc
  cmd_export.cc)
target_link_libraries(ratchet PRIVATE ratchet_study ratchet_sweep ratchet_calibrate ratchet_records
  ratchet_run ratchet_formats ratchet_io models calibration CLI11::CLI11 glog::glog)
ratchet_warnings(ratchet)
# Put the program at build/ratchet, where README and docs/design.md §9 say it is.
set_target_properties(ratchet PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
