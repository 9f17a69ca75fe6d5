# ratchet_calibrate: the inputs and fits of `ratchet calibrate` (docs/calibration.md): tables and
# run directories read with diagnostics, and the laws of the paper fitted over runs.
add_library(ratchet_calibrate fit_tables.cc run_laws.cc options.cc fitted.cc resilient.cc
  polynomial.cc strain_rate.cc run_law_model.cc calibrate.cc)
target_include_directories(ratchet_calibrate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ratchet_calibrate PUBLIC ratchet_run ratchet_formats ratchet_io models calibration)
ratchet_warnings(ratchet_calibrate)
