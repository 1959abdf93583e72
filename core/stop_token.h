#pragma once
// A cooperative stop request (Ctrl-C during training). Long loops poll it where they can
// stop with a consistent result (between Adam steps, between restarts) and return what
// they have, instead of being killed and losing it. Who asks is outside: the CLI counts
// SIGINT / SIGTERM (experiments/cli/interrupt.h), the Python binding runs the
// interpreter's signal handlers (python/src/stop_on_signal.h), a test counts polls.
#include <algorithm>
#include <functional>
#include <utility>

namespace rdfl {

class StopToken {
 public:
  enum Level {
    kRun = 0,
    kStop = 1,          // stop at the next boundary, then score the result as usual
    kStopUnscored = 2,  // a second request: stop, and skip the scoring too
  };

  StopToken() = default;  // never asks to stop
  explicit StopToken(std::function<Level()> poll) : poll_(std::move(poll)) {}

  // The level now. It never falls: a request once seen stays, whatever the source says
  // later (a Python KeyboardInterrupt is consumed when it is seen).
  Level Poll() const {
    if (poll_ && level_ < kStopUnscored) level_ = std::max(level_, poll_());
    return level_;
  }
  bool StopRequested() const { return Poll() >= kStop; }
  bool SkipScoring() const { return Poll() >= kStopUnscored; }

 private:
  std::function<Level()> poll_;
  mutable Level level_ = kRun;
};

}  // namespace rdfl
