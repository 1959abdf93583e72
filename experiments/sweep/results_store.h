#pragma once
// The results of a sweep folder: one JSON line per finished cell in results.jsonl (the
// source of truth) and the same row flattened in results.csv. Every row is written
// with one write(2) on an O_APPEND descriptor and fsync'ed, so a kill at any moment
// leaves whole rows; on opening, a torn last line (a kill mid-write) is cut off and
// the CSV is rebuilt from the JSONL, atomically.
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace rdfl {

class ResultsStore {
 public:
  explicit ResultsStore(std::string dir);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  const std::vector<nlohmann::json>& rows() const { return rows_; }
  bool Has(const std::string& key) const;
  // Appends one row (it must carry a unique "key"). Thread-safe.
  void Append(const nlohmann::json& row);

  static std::vector<std::string> CsvColumns();
  static std::string CsvLine(const nlohmann::json& row);
  // Reads DIR/results.jsonl; throws InputError if a complete line is not valid JSON.
  static std::vector<nlohmann::json> ReadRows(const std::string& dir);

 private:
  std::string dir_;
  std::vector<nlohmann::json> rows_;
  std::set<std::string> keys_;
  std::mutex mutex_;
  int jsonl_fd_ = -1;
  int csv_fd_ = -1;
};

}  // namespace rdfl
