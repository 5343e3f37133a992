// cli/interrupt.cpp — the handlers only set lock-free atomics (async-signal-safe); everything else happens
// in the solver's loop and after it.
#include "cli/interrupt.hpp"

#include <csignal>

namespace rf::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "signal handlers may only touch lock-free atomics");

struct sigaction g_previous_int, g_previous_term;

extern "C" void on_interrupt(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
}

}  // namespace

InterruptHandler::InterruptHandler() {
  g_stop.store(false);
  g_signal.store(0);
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second signal takes the default action: the user insists
  sigaction(SIGINT, &sa, &g_previous_int);
  sigaction(SIGTERM, &sa, &g_previous_term);
}

InterruptHandler::~InterruptHandler() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

const std::atomic<bool>* InterruptHandler::stop_flag() const { return &g_stop; }

int InterruptHandler::signal_received() const { return g_signal.load(); }

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

}  // namespace rf::cli
