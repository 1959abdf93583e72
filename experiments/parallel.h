#pragma once
// Runs f(index, worker) for index = 0 … count−1 on `threads` workers with a static
// assignment (worker k takes k, k+T, …). Exceptions are rethrown on the caller's
// thread, the lowest index first, so errors are reported deterministically.
#include <atomic>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace rdfl {

inline void ParallelFor(int count, int threads, const std::function<void(int, int)>& f) {
  if (threads <= 1 || count <= 1) {
    for (int i = 0; i < count; ++i) f(i, 0);
    return;
  }
  const int workers = std::min(threads, count);
  std::vector<std::exception_ptr> errors(count);
  std::vector<std::thread> pool;
  for (int k = 0; k < workers; ++k)
    pool.emplace_back([&, k] {
      for (int i = k; i < count; i += workers) {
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

// The same with dynamic assignment (an atomic counter): for tasks of very different
// cost. f(index, worker); the caller must not depend on which worker ran what.
inline void ParallelForDynamic(int count, int threads, const std::function<void(int, int)>& f) {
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
      for (int i = next++; i < count; i = next++) {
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

}  // namespace rdfl
