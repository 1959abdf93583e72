#pragma once
// Wall time of a phase (the profiles of `rdfl bench` and the rows' timings):
//   Stopwatch watch;  ...  watch.Seconds()
//   { const ScopedSeconds timer(&stats.solve_seconds); ... }  // the scope's time added
#include <chrono>

namespace rdfl {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void Restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

class ScopedSeconds {
 public:
  explicit ScopedSeconds(double* total) : total_(total) {}
  ~ScopedSeconds() { *total_ += watch_.Seconds(); }
  ScopedSeconds(const ScopedSeconds&) = delete;
  ScopedSeconds& operator=(const ScopedSeconds&) = delete;

 private:
  double* total_;
  Stopwatch watch_;
};

}  // namespace rdfl
