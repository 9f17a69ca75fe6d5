# Tests for models/ (see tests/CMakeLists.txt for ratchet_add_test).
ratchet_add_test(NAME models_test SOURCES models_test.cc
                 LIBS models Ceres::ceres LABELS unit verification)
ratchet_add_test(NAME coefficients_test SOURCES coefficients_test.cc
                 LIBS models ratchet_formats LABELS unit verification)
