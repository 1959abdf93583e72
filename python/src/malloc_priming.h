#pragma once
// Why a DF gradient from Python was 12–17 % slower than from build/rdfl, and what the
// module does about it without taking over the interpreter's malloc.
//
// The solvers allocate and free vectors of 0.1–20 MB many times per gradient. glibc
// serves a block above its mmap threshold with mmap, and gives the top of a heap back
// to the system once more than its trim threshold is free; every such block then comes
// back as fresh pages, one page fault per 4 KiB (≈ 9000 faults per cold gradient on
// navigation at 5·10⁴ pairs). Both thresholds start at 128 KiB and adapt: freeing an
// mmapped block raises the mmap threshold to that block's size (at most 32 MiB,
// DEFAULT_MMAP_THRESHOLD_MAX) and the trim threshold to twice that. build/rdfl sets them
// for good with mallopt (experiments/api/allocator.h: 32 MiB, 1 GiB, 64 MiB top pad),
// which turns the adaptation off for the whole process — a library must not do that.
//
// PrimeMallocThresholds frees one mmapped block of just under 32 MiB at import, so that
// glibc's own rule moves the thresholds to where it would put them after the first
// 32 MiB array any program frees (NumPy's included): mmap above ~32 MiB, trim above
// ~64 MiB free. Adaptation stays on, no top pad is set, and a process keeps at most
// ~64 MiB of freed heap per arena instead of 1 GiB. RDFL_MALLOC_PRIMING=0 in the
// environment skips it; rdfl.configure_allocator() still applies the tool's settings.
// Measured in docs/performance.md ("The Python binding"). A no-op off glibc.
namespace rdfl::python {

// Returns whether it primed (glibc, and not disabled by RDFL_MALLOC_PRIMING=0).
bool PrimeMallocThresholds();

}  // namespace rdfl::python
