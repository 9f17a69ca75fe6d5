# Tests of the virtual biaxial lab (dem/biaxial).
ratchet_add_test(NAME biaxial_sample_test SOURCES sample_test.cc LIBS dem_biaxial LABELS unit)
ratchet_add_test(NAME biaxial_cycle_analysis_test SOURCES cycle_analysis_test.cc LIBS dem_biaxial LABELS unit)
ratchet_add_test(NAME biaxial_driver_test SOURCES driver_test.cc LIBS dem_biaxial LABELS verification)
ratchet_add_test(NAME biaxial_regime_slow_test SOURCES regime_slow_test.cc LIBS dem_biaxial LABELS slow)
ratchet_add_test(NAME biaxial_sample_file_formats_test SOURCES sample_file_formats_test.cc LIBS dem_biaxial LABELS unit)
ratchet_add_test(NAME biaxial_monotonic_analysis_test SOURCES monotonic_analysis_test.cc LIBS dem_biaxial LABELS unit)
ratchet_add_test(NAME biaxial_monotonic_test SOURCES monotonic_test.cc LIBS dem_biaxial LABELS verification)
