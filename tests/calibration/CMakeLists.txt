# Tests for calibration/ and for the `ratchet fit` / `ratchet calibrate` commands
# (see tests/CMakeLists.txt for ratchet_add_test).
ratchet_add_test(NAME nist_test SOURCES nist_test.cc LIBS calibration LABELS verification)
ratchet_add_test(NAME hysteresis_fit_test SOURCES hysteresis_fit_test.cc LIBS calibration LABELS unit)
ratchet_add_test(NAME curve_fit_test SOURCES curve_fit_test.cc LIBS calibration LABELS unit)
ratchet_add_test(NAME resilient_fit_test SOURCES resilient_fit_test.cc LIBS calibration LABELS unit)
ratchet_add_test(NAME polynomial_fit_test SOURCES polynomial_fit_test.cc LIBS calibration Eigen3::Eigen LABELS unit)
ratchet_add_test(NAME power_law_test SOURCES power_law_test.cc LIBS calibration LABELS unit)
