#include "experiments/io/json_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>

#include "core/error.h"
#include "experiments/io/file_output.h"

namespace rdfl {

nlohmann::json ToJson(const Eigen::VectorXd& x) { return std::vector<double>(x.data(), x.data() + x.size()); }

nlohmann::json PreferenceJson(const Preference& w) {
  if (w.size() == 2) return w[0];
  return ToJson(w);
}

void WriteFileAtomic(const std::string& path, const std::string& contents) {
  // A unique temporary in the same folder (rename is atomic only within a file system),
  // written and fsync'ed before the rename, so that readers — and a run killed at any
  // moment — see the old file or the new one, never a mixture or a truncated file.
  CreateParentFolders(path);                  // `--out deep/x.json` in a fresh clone
  const std::size_t slash = path.rfind('/');  // temporaries of `path` left by killed runs
  RemoveStrayTemporaries(slash == std::string::npos ? "." : path.substr(0, std::max<std::size_t>(slash, 1)),
                         {path.substr(slash == std::string::npos ? 0 : slash + 1)},
                         /*only_dead_owners=*/true);
  static std::atomic<unsigned> counter{0};
  const std::string tmp = Cat(path, ".tmp.", ::getpid(), ".", counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError(Cat("--out: cannot write ", Quoted(path), ": ", std::strerror(errno),
                         " (is the folder there and writable?)"));
  std::size_t done = 0;
  while (done < contents.size()) {
    errno = 0;
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      // This write's own cause: write() returning 0 sets no errno, and a stale one misleads.
      const std::string why =
          n < 0 ? std::strerror(errno) : Cat("no bytes written after ", done, "; is the disk full?");
      ::close(fd);
      std::remove(tmp.c_str());
      throw InputError(Cat("--out: writing ", Quoted(tmp), " failed: ", why));
    }
    done += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  const int sync_error = errno;
  const bool closed = ::close(fd) == 0;
  const int close_error = errno;
  if (!synced || !closed) {
    std::remove(tmp.c_str());
    throw InputError(
        Cat("--out: flushing ", Quoted(tmp), " failed: ", std::strerror(synced ? close_error : sync_error)));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(Cat("--out: cannot rename ", Quoted(tmp), " to ", Quoted(path), ": ", why));
  }
}

}  // namespace rdfl

namespace rdfl {

namespace {

// Finds the first non-finite number under `j`: its JSON pointer into *at and value into
// *value. Returns false if every number is finite.
bool FindNonFinite(const nlohmann::json& j, const std::string& path, std::string* at, double* value) {
  if (j.is_number_float()) {
    *at = path.empty() ? "/" : path;
    *value = j.get<double>();
    return !std::isfinite(*value);
  }
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      if (FindNonFinite(j[i], Cat(path, "/", i), at, value)) return true;
  } else if (j.is_object()) {
    for (const auto& [key, item] : j.items())
      if (FindNonFinite(item, Cat(path, "/", key), at, value)) return true;
  }
  return false;
}

// Test-only fault hook: with RDFL_TEST_FAULT=nonfinite-result every checked result has its
// first floating-point number replaced by NaN, so a test can see that each command's
// output goes through RequireFinite before anything is printed or written.
bool InjectNonFinite(nlohmann::json* j) {
  if (j->is_number_float()) {
    *j = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (j->is_array() || j->is_object())
    for (auto& item : *j)
      if (InjectNonFinite(&item)) return true;
  return false;
}

}  // namespace

void RequireFinite(const nlohmann::json& result, const std::string& where) {
  static const bool inject = [] {
    const char* fault = std::getenv("RDFL_TEST_FAULT");
    return fault && std::string(fault) == "nonfinite-result";
  }();
  nlohmann::json injected;
  if (inject) {
    injected = result;
    InjectNonFinite(&injected);
  }
  const nlohmann::json& j = inject ? injected : result;
  std::string at;
  double value = 0.0;
  if (!FindNonFinite(j, "", &at, &value)) return;
  throw NumericalError(
      Cat(where, ": the result ", at, " is ", value,
          " (not a finite number), so nothing is reported; try another --tau, --tolerance or θ"));
}

void FlushStdout() {
  errno = 0;
  std::cout.flush();  // with sync_with_stdio, this fflush()es stdout: its errno is the cause
  int cause = errno;
  const bool stream_failed = !std::cout;
  errno = 0;
  const bool flush_failed = std::fflush(stdout) != 0;
  if (flush_failed && errno) cause = errno;
  if (!stream_failed && !flush_failed && !std::ferror(stdout)) return;
  if (!cause) {
    // The write failed earlier (a buffer filled mid-command) and its errno is gone: ask the
    // descriptor again with one byte, which the failed output no longer minds.
    errno = 0;
    if (::write(STDOUT_FILENO, "\n", 1) < 0) cause = errno;
  }
  throw InputError(
      Cat("stdout: writing the output failed",
          cause ? Cat(" (", std::strerror(cause), ")") : std::string(" (an earlier write failed)"),
          "; is the disk full, or stdout closed?"));
}

}  // namespace rdfl
