#pragma once
// The lock every rdfl process (and every thread in it) takes before it reads the state
// of a sweep folder it will act on or writes to it: flock(2) on DIR/.lock plus a
// process-local mutex (an flock is per open file, so it does not exclude the threads of
// one process). Held only for milliseconds (checking the manifest, claiming a cell,
// appending a row), never while a cell trains, so any number of processes can work on
// one folder together (docs/sweeps.md#many-processes-on-one-folder). The kernel drops the
// lock of a process that dies, so a kill never leaves the folder locked.
#include <mutex>
#include <string>

namespace rdfl {

class FolderLock {
 public:
  explicit FolderLock(const std::string& dir);  // opens (creates) DIR/.lock
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  // BasicLockable: std::lock_guard<FolderLock> holds the folder.
  void lock();
  void unlock();

  static constexpr const char* kFileName = ".lock";

 private:
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace rdfl
