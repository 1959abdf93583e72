#include "experiments/io/file_output.h"

#include <dirent.h>
#include <signal.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace rdfl {

namespace {

bool IsFolder(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool AllDigits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

void CreateFolders(const std::string& dir, const std::string& flag) {
  if (dir.empty()) throw InputError(Cat(flag, ": the folder name is empty"));
  // Each prefix ending before a '/', then the whole path: mkdir -p.
  for (std::size_t at = dir.find('/', 1);; at = dir.find('/', at + 1)) {
    const std::string prefix = at == std::string::npos ? dir : dir.substr(0, at);
    if (!prefix.empty() && !IsFolder(prefix) && ::mkdir(prefix.c_str(), 0755) != 0 && errno != EEXIST)
      throw InputError(Cat(flag, ": cannot create the folder '", prefix, "': ", std::strerror(errno)));
    if (!prefix.empty() && !IsFolder(prefix))
      throw InputError(Cat(flag, ": '", prefix, "' exists but is not a folder"));
    if (at == std::string::npos) return;
  }
}

void CreateParentFolders(const std::string& path, const std::string& flag) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos || slash == 0) return;  // the working folder, or /
  CreateFolders(path.substr(0, slash), flag);
}

namespace {

// "PID.N" -> PID, or 0 if the text is not two runs of digits joined by one dot.
long PidOfSuffix(const std::string& suffix) {
  const std::size_t dot = suffix.find('.');
  if (dot == std::string::npos) return 0;
  const std::string pid = suffix.substr(0, dot), n = suffix.substr(dot + 1);
  if (!AllDigits(pid) || !AllDigits(n) || pid.size() > 9) return 0;
  return std::stol(pid);
}

}  // namespace

long TemporaryOwner(const std::string& name) {
  const std::size_t at = name.rfind(".tmp.");
  return at == std::string::npos || at == 0 ? 0 : PidOfSuffix(name.substr(at + 5));
}

bool IsTemporaryOf(const std::string& name, const std::string& base) {
  const std::string prefix = base + ".tmp.";
  return name.compare(0, prefix.size(), prefix) == 0 && PidOfSuffix(name.substr(prefix.size())) > 0;
}

int RemoveStrayTemporaries(const std::string& dir, const std::vector<std::string>& bases,
                           bool only_dead_owners) {
  DIR* d = ::opendir(dir.c_str());
  if (!d) return 0;
  std::vector<std::string> stray;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    bool temporary = bases.empty() && TemporaryOwner(name) > 0;
    for (const auto& base : bases) temporary = temporary || IsTemporaryOf(name, base);
    if (!temporary) continue;
    const long pid = TemporaryOwner(name);
    const bool alive = ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
    if (!(only_dead_owners && alive)) stray.push_back(name);
  }
  ::closedir(d);
  int removed = 0;
  for (const auto& name : stray) removed += std::remove((dir + "/" + name).c_str()) == 0 ? 1 : 0;
  return removed;
}

}  // namespace rdfl
