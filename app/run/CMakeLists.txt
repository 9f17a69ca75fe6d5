# ratchet_run: one virtual biaxial test (`ratchet simulate`, docs/design.md §8): the driver, the
# run directory and its lock, checkpoints, stop signals, the summary, plots, per-grain fields,
# VTK snapshots, and the hysteresis fit of the run's own loops (also `ratchet fit`).
add_library(ratchet_run
  run_dir.cc
  run_lock.cc
  checkpoint_file.cc
  stop_signals.cc
  summary.cc
  monotonic_summary.cc
  protocol_record.cc
  plots.cc
  field_outputs.cc
  vtk_series.cc
  fit_loops.cc
  fit_run.cc
  compression_cache.cc
  simulate.cc
  simulate_command.cc)
target_include_directories(ratchet_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ratchet_run PUBLIC ratchet_formats ratchet_io dem_biaxial calibration ZLIB::ZLIB)
ratchet_warnings(ratchet_run)
