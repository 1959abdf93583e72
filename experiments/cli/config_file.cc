#include "experiments/cli/config_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <iterator>
#include <sstream>

#include "core/error.h"

namespace rdfl::cli {

namespace po = boost::program_options;

void RefuseFormatPlaceholders(const std::string& text, const std::string& where) {
  // Any %name% (letters and '_'): Boost's templates use %option%, %canonical_option%,
  // %value%, %prefix%, %original_token%, %invalid_line%, … and may add more.
  for (std::size_t open = text.find('%'); open != std::string::npos; open = text.find('%', open + 1)) {
    std::size_t end = open + 1;
    while (end < text.size() && (std::islower(static_cast<unsigned char>(text[end])) || text[end] == '_'))
      ++end;
    if (end > open + 1 && end < text.size() && text[end] == '%')
      throw InputError(
          Cat(where, ": ", Quoted(text.substr(open, end - open + 1)), " is not accepted in flags or values"));
  }
}

void RefuseEmptyValues(const po::parsed_options& parsed, const std::string& where) {
  for (const auto& o : parsed.options)
    for (const auto& v : o.value)
      if (v.empty()) {
        const std::string flag = Cat("--", o.string_key);
        throw InputError(
            where.empty() ? Cat(flag, ": empty value (give a value, or leave the flag out for its default)")
                          : Cat(where, ": key ", Quoted(o.string_key), " (", flag,
                                ") has an empty value (give a value, or leave the key out for its default)"));
      }
}

std::string ReadConfigText(const std::string& path) {
  const std::string where = Cat("--config ", Quoted(path));
  // O_NONBLOCK: opening a FIFO without a writer would wait forever (its type is refused below).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw InputError(Cat("--config: cannot read ", Quoted(path), " (", std::strerror(errno), ")"));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(Cat(where, ": not a regular file", S_ISDIR(st.st_mode) ? " (it is a directory)" : "",
                         "; give an INI file of key = value lines"));
  }
  if (st.st_size > kMaxConfigBytes) {
    ::close(fd);
    throw InputError(Cat(where, ": ", st.st_size, " bytes is larger than a config file can be (",
                         kMaxConfigBytes, " bytes; it holds key = value lines)"));
  }
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(fd, &text[done], text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw InputError(Cat(where, ": read failed (", why, ")"));
    }
    if (n == 0) break;  // the file shrank while being read
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(done);
  return text;
}

void StoreConfigFile(std::istream& in, const std::string& path, const po::options_description& options,
                     const std::set<std::string>& given_on_command_line, po::variables_map* vm) {
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string where = Cat("--config ", Quoted(path));
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw InputError(Cat(where, ": not a text file (a NUL byte at offset ", nul, ")"));
  RefuseFormatPlaceholders(text, where);
  std::istringstream stream(text);
  try {
    po::parsed_options file = po::parse_config_file(stream, options, /*allow_unregistered=*/false);
    RefuseEmptyValues(file, where);
    auto& opts = file.options;
    opts.erase(std::remove_if(opts.begin(), opts.end(),
                              [&](const po::option& o) {
                                return given_on_command_line.count(o.string_key) || o.string_key == "config";
                              }),
               opts.end());
    po::store(file, *vm);
  } catch (const po::error& e) {
    throw InputError(Cat(where, ": ", OneLine(e.what(), 300)));
  }
}

}  // namespace rdfl::cli
