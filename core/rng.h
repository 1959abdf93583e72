#pragma once
// Deterministic random numbers. Seeds for sub-tasks (restarts, rollouts, sweep cells)
// are derived by hashing (splitmix64), never by adding small integers, so streams of
// neighbouring seeds are unrelated.
#include <cstdint>
#include <random>

namespace rdfl {

inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A child seed for sub-stream `index` of `seed`.
inline std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t index) {
  return SplitMix64(SplitMix64(seed) ^ SplitMix64(index + 0x632be59bd9b4e019ULL));
}

using Rng = std::mt19937_64;

}  // namespace rdfl
