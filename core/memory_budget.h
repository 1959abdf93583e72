#pragma once
// Refusing a problem that cannot fit in memory before allocating it: a domain estimates
// the bytes an instance needs from its declared sizes and calls RefuseIfItCannotFit
// first, so `navigation size=2000` is one line and exit 2 at once instead of a 30 s run
// that ends in std::bad_alloc.
#include <string>

namespace rdfl {

// Memory this process can still use, in bytes: MemAvailable from /proc/meminfo, else
// the available physical pages (sysconf), else +infinity when neither is known.
double AvailableMemoryBytes();

// Throws InputError "WHAT needs about X GB of memory (HOW), but only Y GB is available
// (MemAvailable in /proc/meminfo); ADVICE" when needed > available.
void RefuseIfItCannotFit(const std::string& what, double needed_bytes, const std::string& how,
                         const std::string& advice, double available_bytes = AvailableMemoryBytes());

}  // namespace rdfl
