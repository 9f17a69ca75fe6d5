# Tests for dem/ (see tests/CMakeLists.txt for ratchet_add_test).
