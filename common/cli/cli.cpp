#include "common/cli/cli.h"

#include <csignal>

namespace bipedevo {
namespace {

// The one flag a signal handler may touch: a lock-free atomic.
std::atomic<bool> g_stop_requested{false};

void on_signal(int) { g_stop_requested = true; }

}  // namespace

const std::atomic<bool>& stop_on_signals(std::initializer_list<int> signals) {
  struct sigaction action {};
  action.sa_handler = &on_signal;
  sigemptyset(&action.sa_mask);
  for (int signal : signals) sigaction(signal, &action, nullptr);
  return g_stop_requested;
}

}  // namespace bipedevo
