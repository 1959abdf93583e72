#include "core/memory_budget.h"

#include <unistd.h>

#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace rdfl {

double AvailableMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    std::istringstream in(line);
    std::string key;
    double kb = 0.0;
    if (in >> key >> kb && key == "MemAvailable:") return kb * 1024.0;
  }
  const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) return static_cast<double>(pages) * static_cast<double>(page);
  return std::numeric_limits<double>::infinity();
}

void RefuseIfItCannotFit(const std::string& what, double needed_bytes, const std::string& how,
                         const std::string& advice, double available_bytes) {
  if (!(needed_bytes > available_bytes)) return;
  const auto gb = [](double bytes) {
    std::ostringstream out;
    if (bytes >= 1e11)
      out << std::fixed << std::setprecision(0);  // 1000, not 1e+03
    else
      out << std::setprecision(3);
    out << bytes / 1e9;
    return out.str();
  };
  throw InputError(Cat(what, " needs about ", gb(needed_bytes), " GB of memory (", how, "), but only ",
                       gb(available_bytes), " GB is available (MemAvailable in /proc/meminfo); ", advice));
}

}  // namespace rdfl
