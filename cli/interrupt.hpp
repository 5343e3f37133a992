// cli/interrupt.hpp — SIGINT and SIGTERM while a solve runs: the solver stops after its current step, the
// files of the frames computed so far are finished, summary.json says "interrupted", and the program exits
// with 128 + the signal's number (130, 143).
#pragma once
#include <atomic>

namespace rf::cli {

/// Catches SIGINT and SIGTERM while it lives; the handlers before it come back when it is destroyed. The
/// first signal raises stop_flag() (for StaticOptions::stop, DynamicOptions::stop); a second one ends the
/// process as if nothing caught it (the next run in the folder removes what it left: see output_folder.hpp).
class InterruptHandler {
 public:
  InterruptHandler();
  ~InterruptHandler();
  InterruptHandler(const InterruptHandler&) = delete;
  InterruptHandler& operator=(const InterruptHandler&) = delete;

  const std::atomic<bool>* stop_flag() const;
  /// SIGINT or SIGTERM once one has arrived, else 0.
  int signal_received() const;
};

/// "SIGINT", "SIGTERM" or "a signal".
const char* signal_name(int sig);

}  // namespace rf::cli
