# Tests of the file formats and the command-line program.
ratchet_add_test(NAME io_test SOURCES io_test.cc LIBS ratchet_io LABELS unit)
ratchet_add_test(NAME scene_yaml_test SOURCES scene_yaml_test.cc LIBS ratchet_app LABELS unit)
ratchet_add_test(NAME simulate_test SOURCES simulate_test.cc LIBS ratchet_app LABELS verification)
add_dependencies(simulate_test ratchet)
ratchet_add_test(NAME sweep_test SOURCES sweep_test.cc LIBS ratchet_app LABELS verification)
add_dependencies(sweep_test ratchet)
ratchet_add_test(NAME demo_test SOURCES demo_test.cc LIBS ratchet_io LABELS verification)
add_dependencies(demo_test ratchet)
