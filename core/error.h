#pragma once
// Errors are exceptions with a message a person can act on (never an abort).
//  - InputError: a flag, spec, file or option is malformed or out of range. The CLI
//    prints it as one line and exits with status 2.
//  - NumericalError: the mathematics failed (non-convergence, singular system, NaN);
//    the message says where it happened and what to try. Exit status 3.
#include <sstream>
#include <stdexcept>
#include <string>

namespace rdfl {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Concatenates streamable arguments into a string: Cat("got ", x, " rows").
template <class... Args>
std::string Cat(const Args&... args) {
  std::ostringstream out;
  out.precision(12);
  (out << ... << args);
  return out.str();
}

// User text quoted in an error message: '…', at most `max_bytes` bytes of it (cut at a
// UTF-8 character boundary, with the full size said), control bytes shown as '?', so a
// 67 MB binary file or a value with newlines stays one short line on stderr.
std::string Quoted(const std::string& text, std::size_t max_bytes = 200);

// The last line of defence for the CLI's "one line" promise, for messages that may quote
// text through a library (Boost): control bytes replaced, clipped to `max_bytes`.
std::string OneLine(const std::string& message, std::size_t max_bytes = 1200);

}  // namespace rdfl
