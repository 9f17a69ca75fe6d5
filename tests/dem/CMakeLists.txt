# Tests for dem/ (see tests/CMakeLists.txt for ratchet_add_test). One executable per file.
ratchet_add_test(NAME dem_contact_geometry_test SOURCES contact_geometry_test.cc LIBS dem
                 LABELS unit verification)
ratchet_add_test(NAME dem_contact_law_test SOURCES contact_law_test.cc LIBS dem LABELS unit)
ratchet_add_test(NAME dem_collision_test SOURCES collision_test.cc LIBS dem LABELS verification)
ratchet_add_test(NAME dem_integrator_test SOURCES integrator_test.cc LIBS dem LABELS verification)
ratchet_add_test(NAME dem_friction_test SOURCES friction_test.cc LIBS dem LABELS verification)
ratchet_add_test(NAME dem_walls_test SOURCES walls_test.cc LIBS dem LABELS verification)
ratchet_add_test(NAME dem_energy_balance_test SOURCES energy_balance_test.cc LIBS dem
                 LABELS verification)
ratchet_add_test(NAME dem_checkpoint_test SOURCES checkpoint_test.cc LIBS dem LABELS unit)
ratchet_add_test(NAME dem_particle_file_test SOURCES particle_file_test.cc LIBS dem LABELS unit)
ratchet_add_test(NAME dem_measurements_test SOURCES measurements_test.cc LIBS dem
                 LABELS verification)
ratchet_add_test(NAME dem_tangential_law_test SOURCES tangential_law_test.cc LIBS dem
                 LABELS unit verification)
ratchet_add_test(NAME dem_threads_test SOURCES threads_test.cc LIBS dem LABELS unit)
ratchet_add_test(NAME dem_team_plan_test SOURCES team_plan_test.cc LIBS dem LABELS unit)
ratchet_add_test(NAME dem_spatial_sort_test SOURCES spatial_sort_test.cc LIBS dem LABELS unit)
ratchet_add_test(NAME dem_rolling_law_test SOURCES rolling_law_test.cc LIBS dem
                 LABELS unit verification)
ratchet_add_test(NAME dem_simd_test SOURCES simd_test.cc LIBS dem LABELS unit verification)
