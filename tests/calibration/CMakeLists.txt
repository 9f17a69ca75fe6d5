# Tests for calibration/ and for the `ratchet fit` / `ratchet calibrate` commands
# (see tests/CMakeLists.txt for ratchet_add_test).
ratchet_add_test(NAME nist_test SOURCES nist_test.cc LIBS calibration LABELS verification)
