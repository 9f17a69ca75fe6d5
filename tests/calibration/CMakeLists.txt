# Tests for calibration/ (see tests/CMakeLists.txt for ratchet_add_test).
