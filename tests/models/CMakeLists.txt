# Tests for models/ (see tests/CMakeLists.txt for ratchet_add_test).
