#include "experiments/sweep/results_store.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "experiments/json_io.h"

namespace rdfl {

namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteAll(int fd, const std::string& text, const std::string& path) {
  // One write for the whole line: O_APPEND makes it land contiguously at the end.
  errno = 0;
  const ssize_t n = ::write(fd, text.data(), text.size());
  // The cause of this write: a short count sets no errno, and a stale one would be
  // misleading ("Numerical result out of range" was once reported for a full disk).
  const std::string cause = n < 0 ? std::strerror(errno)
                                  : Cat("only ", n, " of ", text.size(), " bytes written; is the disk full?");
  if (n != static_cast<ssize_t>(text.size()))
    throw InputError(Cat("--out: writing ", Quoted(path), " failed: ", cause));
  if (::fsync(fd) != 0)
    throw InputError(Cat("--out: flushing ", Quoted(path), " failed: ", std::strerror(errno)));
}

std::string CsvEscape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Field(const nlohmann::json& v) {
  if (v.is_string()) return CsvEscape(v.get<std::string>());
  if (v.is_null()) return "";
  return CsvEscape(v.dump());
}

}  // namespace

std::vector<std::string> ResultsStore::CsvColumns() {
  return {"key",    "index",   "method",   "lambda",        "pw",       "w_train", "seed_index",
          "seed",   "J_train", "J_avg",    "objective",     "theta",    "per_w",   "wall_seconds",
          "health", "git_commit"};
}

std::string ResultsStore::CsvLine(const nlohmann::json& row) {
  std::string line;
  bool first = true;
  for (const auto& c : CsvColumns()) {
    line += (first ? "" : ",") + (row.contains(c) ? Field(row[c]) : std::string());
    first = false;
  }
  return line + "\n";
}

std::vector<nlohmann::json> ResultsStore::ReadRows(const std::string& dir) {
  const std::string path = dir + "/results.jsonl";
  const std::string text = Slurp(path);
  std::vector<nlohmann::json> rows;
  std::size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // a torn last line: not a finished cell
    ++line_no;
    try {
      rows.push_back(nlohmann::json::parse(text.substr(start, end - start)));
    } catch (const nlohmann::json::exception&) {
      throw InputError(Cat(path, ": line ", line_no, " is not valid JSON; the file was edited or corrupted"));
    }
    start = end + 1;
  }
  return rows;
}

ResultsStore::ResultsStore(std::string dir) : dir_(std::move(dir)) {
  ::mkdir(dir_.c_str(), 0755);
  struct stat st {};
  if (::stat(dir_.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw InputError(Cat("--out: cannot create the folder '", dir_, "'"));
  rows_ = ReadRows(dir_);
  // Rewrite both files from the complete rows (drops a torn line, rebuilds the CSV).
  std::string jsonl, csv;
  for (const auto& c : CsvColumns()) csv += (csv.empty() ? "" : ",") + c;
  csv += "\n";
  for (const auto& row : rows_) {
    const std::string key = row.value("key", "");
    if (!keys_.insert(key).second) throw InputError(Cat(dir_, "/results.jsonl: cell ", key, " appears twice"));
    jsonl += row.dump() + "\n";
    csv += CsvLine(row);
  }
  WriteFileAtomic(dir_ + "/results.jsonl", jsonl);
  WriteFileAtomic(dir_ + "/results.csv", csv);
  jsonl_fd_ = ::open((dir_ + "/results.jsonl").c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  csv_fd_ = ::open((dir_ + "/results.csv").c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (jsonl_fd_ < 0 || csv_fd_ < 0) throw InputError(Cat("--out: cannot open the results in '", dir_, "'"));
}

ResultsStore::~ResultsStore() {
  if (jsonl_fd_ >= 0) ::close(jsonl_fd_);
  if (csv_fd_ >= 0) ::close(csv_fd_);
}

bool ResultsStore::Has(const std::string& key) const { return keys_.count(key) > 0; }

void ResultsStore::Append(const nlohmann::json& row) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string key = row.at("key").get<std::string>();
  if (!keys_.insert(key).second) throw InputError(Cat("sweep: cell ", key, " was finished twice"));
  // JSONL first: it is the source of truth; the CSV is rebuilt from it on resume.
  WriteAll(jsonl_fd_, row.dump() + "\n", dir_ + "/results.jsonl");
  WriteAll(csv_fd_, CsvLine(row), dir_ + "/results.csv");
  rows_.push_back(row);
}

}  // namespace rdfl
