#include "app/run/stop_signals.h"

#include <signal.h>

#include <atomic>
#include <csignal>

namespace app {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
std::atomic<int> g_installed{0};
struct sigaction g_old_int {}, g_old_term {};

extern "C" void OnStopSignal(int sig) { g_stop_signal = sig; }

}  // namespace

StopSignals::StopSignals() {
  g_stop_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second signal takes the default action: kill
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
  ++g_installed;
}

StopSignals::~StopSignals() {
  --g_installed;
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

int StopRequested() { return static_cast<int>(g_stop_signal); }

bool StopSignalsInstalled() { return g_installed.load() > 0; }

const char* SignalName(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

}  // namespace app
