# Tests of the command-line program and the layers behind it, one folder per app/ folder (see
# tests/CMakeLists.txt for ratchet_add_test). Tests that run the program depend on it.
function(ratchet_add_program_test)
  ratchet_add_test(${ARGN})
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_dependencies(${T_NAME} ratchet)
endfunction()

# app/io
ratchet_add_test(NAME io_test SOURCES io/io_test.cc LIBS ratchet_io LABELS unit)
# app/formats
ratchet_add_test(NAME scene_file_test SOURCES formats/scene_file_test.cc LIBS ratchet_formats LABELS unit)
ratchet_add_test(NAME material_file_test SOURCES formats/material_file_test.cc
                 LIBS ratchet_formats LABELS unit)
ratchet_add_test(NAME material_schema_test SOURCES formats/material_schema_test.cc
                 LIBS ratchet_formats yaml-cpp LABELS unit)
ratchet_add_test(NAME export_test SOURCES formats/export_test.cc LIBS ratchet_formats LABELS unit)
# app/run
ratchet_add_program_test(NAME simulate_test SOURCES run/simulate_test.cc LIBS ratchet_app
                         LABELS verification)
ratchet_add_program_test(NAME compression_cache_test SOURCES run/compression_cache_test.cc
                         LIBS ratchet_app LABELS verification)
ratchet_add_program_test(NAME protocol_record_test SOURCES run/protocol_record_test.cc
                         LIBS ratchet_app yaml-cpp LABELS verification)
ratchet_add_test(NAME vtk_series_test SOURCES run/vtk_series_test.cc LIBS ratchet_run LABELS unit)
ratchet_add_test(NAME fit_loops_test SOURCES run/fit_loops_test.cc LIBS ratchet_run LABELS unit)
# app/records
ratchet_add_program_test(NAME records_test SOURCES records/records_test.cc LIBS ratchet_records
                         LABELS unit)
# app/calibrate
ratchet_add_test(NAME run_laws_test SOURCES calibrate/run_laws_test.cc LIBS ratchet_calibrate
                 LABELS unit)
ratchet_add_test(NAME calibrate_test SOURCES calibrate/calibrate_test.cc LIBS ratchet_calibrate
                 LABELS unit)
# app/sweep
ratchet_add_program_test(NAME sweep_test SOURCES sweep/sweep_test.cc LIBS ratchet_app
                         LABELS verification)
ratchet_add_test(NAME tangential_law_slow_test SOURCES sweep/tangential_law_slow_test.cc
                 LIBS ratchet_app LABELS slow)
# app/study
ratchet_add_program_test(NAME stability_test SOURCES study/stability_test.cc LIBS ratchet_app
                         LABELS verification)
ratchet_add_test(NAME convergence_analysis_test SOURCES study/convergence_analysis_test.cc
                 LIBS ratchet_app LABELS unit)
ratchet_add_program_test(NAME convergence_test SOURCES study/convergence_test.cc LIBS ratchet_app
                         LABELS verification)
ratchet_add_test(NAME demo_plot_test SOURCES study/demo_plot_test.cc LIBS ratchet_app LABELS unit)
ratchet_add_test(NAME paper_cost_test SOURCES study/paper_cost_test.cc LIBS ratchet_app LABELS unit)
ratchet_add_program_test(NAME paper_test SOURCES study/paper_test.cc LIBS ratchet_io LABELS slow)
# app/cli: the program as a user calls it
ratchet_add_program_test(NAME demo_test SOURCES cli/demo_test.cc LIBS ratchet_io LABELS verification)
ratchet_add_program_test(NAME calibration_commands_test SOURCES cli/calibration_commands_test.cc
                         LIBS ratchet_formats ratchet_io yaml-cpp LABELS unit)
# Across the program: the reliability cases of issue 12, and the fuzz test: a quick subset in
# the default run (label fuzz), the whole corpus (FuzzFull.*) with `slow`.
ratchet_add_program_test(NAME reliability_test SOURCES reliability_test.cc LIBS ratchet_app
                         LABELS verification)
ratchet_add_program_test(NAME fuzz_test SOURCES fuzz_test.cc LIBS ratchet_io LABELS fuzz)
ratchet_add_program_test(NAME fuzz_full_test SOURCES fuzz_test.cc LIBS ratchet_io LABELS slow)
target_compile_definitions(fuzz_full_test PRIVATE RATCHET_FUZZ_FULL=1)
