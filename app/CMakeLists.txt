# The command-line program and the logic behind its subcommands, one folder per concept
# (docs/design.md §10). Each folder is one library; a folder uses only those listed before it:
#
#   io         strict YAML, CSV with diagnostics, atomic files, numbers, plots, errors, version
#   formats    the files users hand in or get back: scene, material, laboratory tables,
#              protocols, exports and cards
#   run        one virtual test: simulate, the run directory, its summary, plots, fields, the
#              in-memory loop fit
#   records    laboratory records reduced like a laboratory (AASHTO T 307)
#   calibrate  fit tables and run laws (the inputs and fits of `ratchet calibrate`)
#   sweep      sweep definitions and the parallel runner
#   study      numerical studies: stability, convergence, the paper
#   cli        main(), the subcommand registry and one thin cmd_<name>.cc per subcommand
add_subdirectory(io)
add_subdirectory(formats)
add_subdirectory(run)
add_subdirectory(records)
add_subdirectory(calibrate)
add_subdirectory(sweep)
add_subdirectory(study)
add_subdirectory(cli)

# Everything behind the program, for tests that drive several layers.
add_library(ratchet_app INTERFACE)
target_link_libraries(ratchet_app INTERFACE ratchet_study ratchet_sweep ratchet_calibrate
  ratchet_records ratchet_run ratchet_formats ratchet_io)
