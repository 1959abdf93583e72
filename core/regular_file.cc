#include "core/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace rdfl {

namespace {

std::string KindOf(mode_t mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string FileKind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "missing";
  return KindOf(st.st_mode);
}

std::string ReadRegularFile(const std::string& path, const std::string& what, long long max_bytes) {
  // O_NONBLOCK: open(2) of a FIFO without a writer would otherwise wait for one forever.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw InputError(Cat(what, ": cannot read the file (", std::strerror(errno), ")"));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const std::string kind = KindOf(st.st_mode);
    ::close(fd);
    throw InputError(Cat(what, ": it is ", kind.empty() ? "unreadable" : kind, ", not a regular file"));
  }
  if (max_bytes >= 0 && st.st_size > max_bytes) {
    ::close(fd);
    throw InputError(
        Cat(what, ": ", st.st_size, " bytes, more than the ", max_bytes, " bytes such a file can be"));
  }
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw InputError(Cat(what, ": reading the file failed (", why, ")"));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (max_bytes >= 0 && static_cast<long long>(text.size()) > max_bytes) {  // it grew while read
      ::close(fd);
      throw InputError(Cat(what, ": more than the ", max_bytes, " bytes such a file can be"));
    }
  }
  ::close(fd);
  return text;
}

}  // namespace rdfl
