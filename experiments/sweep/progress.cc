#include "experiments/sweep/progress.h"

#include <unistd.h>

#include <cstdio>

namespace rdfl {

std::string FormatDuration(double seconds) {
  char buf[32];
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

Progress::Progress(std::string label, int total, int already_done)
    : label_(std::move(label)),
      total_(total),
      done_(already_done),
      start_done_(already_done),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void Progress::Tick(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int fresh = done_ - start_done_;
  const double eta = fresh > 0 ? elapsed / fresh * (total_ - done_) : 0.0;
  if (tty_) {
    const int width = 30, filled = total_ > 0 ? width * done_ / total_ : width;
    std::fprintf(stderr, "\r%s [%s%s] %d/%d, ETA %s   ", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done_, total_, FormatDuration(eta).c_str());
  } else {
    std::fprintf(stderr, "%s: %d/%d done (%s), elapsed %s, ETA %s\n", label_.c_str(), done_, total_,
                 what.c_str(), FormatDuration(elapsed).c_str(), FormatDuration(eta).c_str());
  }
  std::fflush(stderr);
}

void Progress::Finish() {
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace rdfl
