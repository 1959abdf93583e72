#pragma once
// Progress on stderr for runs of minutes: a redrawn bar on a terminal, plain lines
// otherwise (logs, CI). Thread-safe.
#include <chrono>
#include <mutex>
#include <string>

namespace rdfl {

class Progress {
 public:
  Progress(std::string label, int total, int already_done);
  void Tick(const std::string& what);  // one more unit finished
  void Finish();

 private:
  std::string label_;
  int total_, done_, start_done_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

std::string FormatDuration(double seconds);  // "1h02m", "3m05s", "12s"

}  // namespace rdfl
