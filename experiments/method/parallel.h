#pragma once
// Runs f(index, worker) for index = 0 … count−1 on up to `threads` workers.
// Exceptions are rethrown on the caller's thread, the lowest index first, so errors are
// reported deterministically. ParallelFor assigns statically (worker k takes k, k+T, …);
// ParallelForDynamic hands out indices from a shared counter, for tasks of very
// different cost. Either way the caller must not depend on which worker ran what.
#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace rdfl {

namespace parallel_detail {

inline void Run(int count, int threads, bool dynamic, const std::function<void(int, int)>& f) {
  if (threads <= 1 || count <= 1) {
    for (int i = 0; i < count; ++i) f(i, 0);
    return;
  }
  const int workers = std::min(threads, count);
  std::vector<std::exception_ptr> errors(count);
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int k = 0; k < workers; ++k)
    pool.emplace_back([&, k] {
      for (int i = dynamic ? next++ : k; i < count; i = dynamic ? next++ : i + workers) {
        try {
          f(i, k);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    });
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace parallel_detail

inline void ParallelFor(int count, int threads, const std::function<void(int, int)>& f) {
  parallel_detail::Run(count, threads, false, f);
}

inline void ParallelForDynamic(int count, int threads, const std::function<void(int, int)>& f) {
  parallel_detail::Run(count, threads, true, f);
}

}  // namespace rdfl
