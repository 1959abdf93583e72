#pragma once
// The results of a sweep folder: one JSON line per finished cell in results.jsonl (the
// source of truth) and the same row flattened in results.csv. Every row is written
// with one write(2) on an O_APPEND descriptor and fsync'ed, so a kill at any moment
// leaves whole rows and at most a torn last line.
//
// Any number of processes may hold a store on one folder at once (shards, identical
// sweeps, a resume beside a running sweep): every change is made under the folder lock
// (folder_lock.h), results.jsonl is only ever appended to or has a torn tail cut off in
// place (never replaced by a rename, which would strand another process's appends in a
// deleted file), and before a process starts a cell it re-reads the rows the others
// appended and claims the cell (cell_claims.h). So every cell is computed once.
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "experiments/sweep/cell_claims.h"
#include "experiments/sweep/folder_lock.h"

namespace rdfl {

class ResultsStore {
 public:
  // Call with `lock` held: reads the rows (each validated), cuts off a torn last line,
  // rebuilds results.csv from results.jsonl (atomically) and registers this process's
  // claims. Throws InputError naming the file and line of a bad or repeated row.
  ResultsStore(std::string dir, std::shared_ptr<FolderLock> lock);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  // The rows read so far, in file order (row i is line i + 1 of results.jsonl).
  std::vector<nlohmann::json> rows() const;
  bool Has(const std::string& key) const;
  // True if this process may compute the cell: it is neither finished (after reading the
  // rows other processes appended) nor claimed by another live process. Then it is
  // claimed for this process. Thread-safe; takes the folder lock.
  bool Claim(const std::string& key);
  // Appends one row (with a "key"); false, writing nothing, if another process has
  // already appended that cell. Thread-safe; takes the folder lock.
  bool Append(const nlohmann::json& row);
  // Reads the rows other processes appended since the last call (takes the folder lock).
  void Reload();

  // Reads DIR/results.jsonl without locking (appends are whole lines; a torn last line
  // is skipped). Throws InputError if DIR or the file does not exist, or a complete line
  // is not a valid row (naming the file, the line and the field).
  static std::vector<nlohmann::json> ReadRows(const std::string& dir);

  static constexpr const char* kJsonl = "results.jsonl";
  static constexpr const char* kCsv = "results.csv";

 private:
  void Refresh();     // with the folder lock held: reads the rows appended since the last call
  void RewriteCsv();  // with the folder lock held: results.csv from every row (flat_row.h), atomically

  std::string dir_, jsonl_path_, csv_path_;
  std::shared_ptr<FolderLock> lock_;
  std::unique_ptr<CellClaims> claims_;
  mutable std::mutex mutex_;  // rows_, keys_, offset_ (inside the folder lock when both are taken)
  std::vector<nlohmann::json> rows_;
  std::set<std::string> keys_;
  long long offset_ = 0;  // bytes of results.jsonl read into rows_
  int jsonl_fd_ = -1;
};

}  // namespace rdfl
