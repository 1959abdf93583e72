#pragma once
// Which cells the live processes on one sweep folder are computing, so that shards,
// identical sweeps and a resume beside a running sweep share the cells instead of
// computing them twice. Each process holds DIR/.claims/HOST.PID.N open with an exclusive
// flock(2) for its lifetime and appends the key of every cell it starts. A claim file
// whose flock can be taken belongs to a process that has died (the kernel dropped its
// lock): its claims are void and the file is removed. Every call must be made with the
// folder lock held (folder_lock.h), so a file is never judged while its owner is still
// creating it.
#include <set>
#include <string>
#include <vector>

namespace rdfl {

class CellClaims {
 public:
  explicit CellClaims(const std::string& dir);  // creates this process's claim file
  ~CellClaims();                                // removes it (its cells are in the store)
  CellClaims(const CellClaims&) = delete;
  CellClaims& operator=(const CellClaims&) = delete;

  // The keys claimed by other live processes; removes the claim files of dead ones.
  std::set<std::string> ClaimedByOthers() const;
  void Claim(const std::string& key);

  // The claim files in DIR held by live processes (HOST.PID.N), without taking the folder
  // lock or changing anything: a folder some sweep is still running in.
  static std::vector<std::string> LiveOwners(const std::string& dir);

  static constexpr const char* kFolderName = ".claims";

 private:
  std::string folder_, name_;
  int fd_ = -1;
};

}  // namespace rdfl
