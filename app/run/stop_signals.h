// SIGINT and SIGTERM as a request to stop cleanly: while a StopSignals object lives, the first
// such signal only sets a flag that long loops poll (StopRequested) at their next step boundary,
// where they write a checkpoint and return; the exit status is then 128 + the signal (130 for
// SIGINT, 143 for SIGTERM), as a shell reports a killed process. A second signal kills at once
// (the handlers are reset after the first).
#pragma once

namespace app {

class StopSignals {
 public:
  StopSignals();   // installs the handlers and clears the flag
  ~StopSignals();  // restores the previous handlers
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

// The signal that asked to stop (SIGINT, SIGTERM), or 0.
int StopRequested();

// Whether a StopSignals object lives (a sweep installs the handlers once for all its members).
bool StopSignalsInstalled();

// "SIGINT" / "SIGTERM" / "signal N".
const char* SignalName(int sig);

}  // namespace app
