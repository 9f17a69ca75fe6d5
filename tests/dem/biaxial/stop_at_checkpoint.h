// An observer that saves the test at its n-th checkpoint and stops the run there, for the tests
// of bit-identical resume (monotonic_test.cc, protocol_test.cc).
#pragma once

#include <sstream>

#include "dem/biaxial/driver.h"

namespace biaxial::testing {

struct StopAtCheckpoint : BiaxialObserver {
  int after, seen = 0;
  std::stringstream blob{std::ios::in | std::ios::out | std::ios::binary};  // the saved state
  explicit StopAtCheckpoint(int n) : after(n) {}
  void OnCheckpoint(const BiaxialTest& t) override {
    if (++seen == after) t.Save(blob);
  }
  bool KeepGoing() override { return seen < after; }
};

}  // namespace biaxial::testing
