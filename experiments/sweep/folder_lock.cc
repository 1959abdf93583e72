#include "experiments/sweep/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace rdfl {

FolderLock::FolderLock(const std::string& dir) : path_(dir + "/" + kFileName) {
  // O_CLOEXEC: a child process must not inherit the descriptor, or it would hold the lock.
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(Cat("--out: cannot open the lock file '", path_, "': ", std::strerror(errno)));
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

void FolderLock::lock() {
  mutex_.lock();
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const std::string why = std::strerror(errno);
    mutex_.unlock();
    throw InputError(Cat("--out: cannot lock '", path_, "': ", why,
                         " (does the file system support flock? on NFS mount with local_lock=none)"));
  }
}

void FolderLock::unlock() {
  ::flock(fd_, LOCK_UN);
  mutex_.unlock();
}

}  // namespace rdfl
