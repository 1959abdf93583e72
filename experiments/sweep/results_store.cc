#include "experiments/sweep/results_store.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/regular_file.h"
#include "experiments/io/json_io.h"
#include "experiments/sweep/flat_row.h"
#include "experiments/sweep/row_schema.h"

namespace rdfl {

namespace {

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

// Parses the complete lines of `text` (line numbers from first_line) into rows; returns
// the bytes consumed, i.e. up to and including the last '\n'.
std::size_t ParseLines(const std::string& text, int first_line, const std::string& path,
                       std::vector<nlohmann::json>* rows) {
  std::size_t start = 0;
  int line = first_line;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // a torn last line: not a finished cell
    const std::string where = Cat(path, ":", line);
    nlohmann::json row;
    try {
      row = nlohmann::json::parse(text.substr(start, end - start));
    } catch (const nlohmann::json::exception&) {
      throw InputError(Cat(where, ": not valid JSON; the file was edited or corrupted"));
    }
    ValidateSweepRow(row, where);
    rows->push_back(std::move(row));
    start = end + 1;
    ++line;
  }
  return start;
}

std::string ReadFrom(int fd, long long offset, const std::string& path) {
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::pread(fd, buffer, sizeof buffer, static_cast<off_t>(offset + text.size()));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(Cat("--out: reading '", path, "' failed: ", std::strerror(errno)));
    if (n == 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace

std::vector<nlohmann::json> ResultsStore::ReadRows(const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) throw InputError(Cat("'", dir, "': no such folder"));
  if (!S_ISDIR(st.st_mode)) throw InputError(Cat("'", dir, "' is not a folder (expected a sweep folder)"));
  const std::string path = dir + "/" + kJsonl;
  if (FileKind(path) == "missing")
    throw InputError(Cat("'", dir, "' holds no sweep results (no ", kJsonl, ")"));
  std::vector<nlohmann::json> rows;
  ParseLines(ReadRegularFile(path, path), 1, path, &rows);
  return rows;
}

ResultsStore::ResultsStore(std::string dir, std::shared_ptr<FolderLock> lock)
    : dir_(std::move(dir)),
      jsonl_path_(dir_ + "/" + kJsonl),
      csv_path_(dir_ + "/" + kCsv),
      lock_(std::move(lock)) {
  jsonl_fd_ = ::open(jsonl_path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (jsonl_fd_ < 0) throw InputError(Cat("--out: cannot open '", jsonl_path_, "': ", std::strerror(errno)));
  Refresh();
  // The CSV is derived: rebuilt from the complete rows (a row whose CSV line a kill
  // prevented is added). Safe to replace, as appenders open it by name under the lock.
  RewriteCsv();
  claims_ = std::make_unique<CellClaims>(dir_);
}

ResultsStore::~ResultsStore() {
  if (jsonl_fd_ >= 0) ::close(jsonl_fd_);
}

void ResultsStore::Refresh() {
  const std::string text = ReadFrom(jsonl_fd_, offset_, jsonl_path_);
  std::vector<nlohmann::json> fresh;
  std::lock_guard<std::mutex> guard(mutex_);
  const std::size_t used = ParseLines(text, static_cast<int>(rows_.size()) + 1, jsonl_path_, &fresh);
  for (auto& row : fresh) {
    const std::string key = row["key"];
    if (!keys_.insert(key).second)
      throw InputError(Cat(jsonl_path_, ":", rows_.size() + 1, ": cell ", key, " appears twice"));
    rows_.push_back(std::move(row));
  }
  offset_ += static_cast<long long>(used);
  // Every writer appends whole lines under the folder lock, which we hold: bytes after
  // the last newline are a line torn by a process that died mid-write. Cut them off in
  // place (the file is never replaced, so other processes' descriptors stay valid).
  if (used < text.size() && ::ftruncate(jsonl_fd_, static_cast<off_t>(offset_)) != 0)
    throw InputError(
        Cat("--out: cannot cut the torn last line of '", jsonl_path_, "': ", std::strerror(errno)));
}

void ResultsStore::RewriteCsv() {
  const std::vector<nlohmann::json> all = rows();
  const std::vector<std::string> columns = FlatColumns(all);
  std::string csv = columns.empty() ? std::string() : CsvHeaderLine(columns);  // no rows yet: an empty file
  for (const auto& row : all) csv += CsvRowLine(row, columns);
  WriteFileAtomic(csv_path_, csv);
}

std::vector<nlohmann::json> ResultsStore::rows() const {
  std::lock_guard<std::mutex> guard(mutex_);
  return rows_;
}

bool ResultsStore::Has(const std::string& key) const {
  std::lock_guard<std::mutex> guard(mutex_);
  return keys_.count(key) > 0;
}

void ResultsStore::Reload() {
  std::lock_guard<FolderLock> folder(*lock_);
  Refresh();
}

bool ResultsStore::Claim(const std::string& key) {
  std::lock_guard<FolderLock> folder(*lock_);
  Refresh();
  if (Has(key) || claims_->ClaimedByOthers().count(key)) return false;
  claims_->Claim(key);
  return true;
}

bool ResultsStore::Append(const nlohmann::json& row) {
  const std::string key = row.at("key").get<std::string>();
  std::lock_guard<FolderLock> folder(*lock_);
  Refresh();
  if (Has(key)) return false;
  // JSONL first: it is the source of truth; the CSV is rebuilt from it on opening.
  const std::string line = row.dump() + "\n";
  WriteAll(jsonl_fd_, line, jsonl_path_);
  {
    std::lock_guard<std::mutex> guard(mutex_);
    offset_ += static_cast<long long>(line.size());
    keys_.insert(key);
    rows_.push_back(row);
  }
  // The columns follow the rows (a domain option, an --eval-pw region): a row with a column
  // the file's header lacks (a row of a newer schema beside older ones) rewrites the CSV.
  std::vector<std::string> columns;
  {
    std::ifstream in(csv_path_);
    std::string header;
    if (in && std::getline(in, header) && !header.empty()) columns = ParseCsvHeader(header);
  }
  bool fits = !columns.empty();
  for (const auto& [column, value] : FlattenRow(row))
    fits = fits && std::find(columns.begin(), columns.end(), column) != columns.end();
  if (!fits) {
    RewriteCsv();
    return true;
  }
  const int csv = ::open(csv_path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC, 0644);
  if (csv < 0) throw InputError(Cat("--out: cannot open '", csv_path_, "': ", std::strerror(errno)));
  try {
    WriteAll(csv, CsvRowLine(row, columns), csv_path_);
  } catch (...) {
    ::close(csv);
    throw;
  }
  ::close(csv);
  return true;
}

}  // namespace rdfl
