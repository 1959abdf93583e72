#include "experiments/sweep/cell_claims.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/error.h"
#include "experiments/io/file_output.h"

namespace rdfl {

namespace {

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "host";
  for (char* c = name; *c; ++c)
    if (*c == '/' || *c == '.') *c = '_';
  return name;
}

}  // namespace

CellClaims::CellClaims(const std::string& dir) : folder_(dir + "/" + kFolderName) {
  CreateFolders(folder_);
  static std::atomic<unsigned> counter{0};  // several stores in one process (tests)
  name_ = Cat(HostName(), ".", ::getpid(), ".", counter++);
  const std::string path = folder_ + "/" + name_;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0 || ::flock(fd_, LOCK_EX | LOCK_NB) != 0)
    throw InputError(Cat("--out: cannot create the claim file '", path, "': ", std::strerror(errno)));
}

CellClaims::~CellClaims() {
  if (fd_ < 0) return;
  std::remove((folder_ + "/" + name_).c_str());
  ::close(fd_);
}

std::set<std::string> CellClaims::ClaimedByOthers() const {
  std::set<std::string> keys;
  DIR* d = ::opendir(folder_.c_str());
  if (!d) return keys;
  std::vector<std::string> names;
  while (const dirent* e = ::readdir(d))
    if (e->d_name[0] != '.' && name_ != e->d_name) names.push_back(e->d_name);
  ::closedir(d);
  for (const auto& name : names) {
    const std::string path = folder_ + "/" + name;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {  // its owner is gone
      std::remove(path.c_str());
      ::close(fd);
      continue;
    }
    ::close(fd);
    std::ifstream in(path);
    for (std::string key; std::getline(in, key);)
      if (!key.empty()) keys.insert(key);  // a torn last key cannot match a real one
  }
  return keys;
}

std::vector<std::string> CellClaims::LiveOwners(const std::string& dir) {
  std::vector<std::string> live;
  const std::string folder = dir + "/" + kFolderName;
  DIR* d = ::opendir(folder.c_str());
  if (!d) return live;
  std::vector<std::string> names;
  while (const dirent* e = ::readdir(d))
    if (e->d_name[0] != '.') names.push_back(e->d_name);
  ::closedir(d);
  for (const auto& name : names) {
    const int fd = ::open((folder + "/" + name).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    // A shared lock is refused only while the owner holds its exclusive one; it is
    // dropped again at close.
    if (::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) live.push_back(name);
    ::close(fd);
  }
  return live;
}

void CellClaims::Claim(const std::string& key) {
  const std::string line = key + "\n";
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
    throw InputError(
        Cat("--out: writing the claim file '", folder_, "/", name_, "' failed: ", std::strerror(errno)));
}

}  // namespace rdfl
