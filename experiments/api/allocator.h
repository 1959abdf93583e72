#pragma once
// Process-wide malloc settings for the rdfl tool, applied first thing in main().
namespace rdfl::cli {

// glibc by default serves blocks above 128 KiB with mmap and returns the top of the
// heap to the system once 128 KiB are free; the solvers allocate and free n-long and
// n·m-long vectors (0.1–8 MB) thousands of times per gradient, so every one of them
// came back as fresh pages, each a page fault (costly in a VM). Measured on navigation
// at 5·10⁴ pairs, one thread: DF 0.127 → 0.047 s, RDF 0.87 → 0.61 s
// (docs/performance.md). Threads other than the main one were barely affected (their
// arenas are not trimmed the same way). No effect on results; a no-op off glibc.
void ConfigureAllocator();

}  // namespace rdfl::cli
