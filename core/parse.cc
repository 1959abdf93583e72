#include "core/parse.h"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"

namespace rdfl {

namespace {

// The longest prefix of `text` of at most `max_bytes` bytes that ends on a UTF-8
// character boundary, with control bytes shown as '?'.
std::string PrintablePrefix(const std::string& text, std::size_t max_bytes) {
  std::size_t cut = std::min(text.size(), max_bytes);
  while (cut > 0 && cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  std::string out = text.substr(0, cut);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = '?';
  return out;
}

}  // namespace

std::string Quoted(const std::string& text, std::size_t max_bytes) {
  const std::string shown = PrintablePrefix(text, max_bytes);
  return shown.size() == text.size() ? Cat("'", shown, "'") : Cat("'", shown, "…' (", text.size(), " bytes)");
}

std::string OneLine(const std::string& message, std::size_t max_bytes) {
  const std::string shown = PrintablePrefix(message, max_bytes);
  return shown.size() == message.size() ? shown
                                        : Cat(shown, "… (message of ", message.size(), " bytes clipped)");
}

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true) {
    const auto pos = text.find(sep, start);
    parts.push_back(text.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return parts;
}

std::string Trim(const std::string& text) {
  const auto b = text.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = text.find_last_not_of(" \t\r\n");
  return text.substr(b, e - b + 1);
}

double ParseDouble(const std::string& raw, const std::string& what) {
  const std::string text = Trim(raw);
  if (text.empty()) throw InputError(Cat(what, ": expected a number (got an empty value)"));
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(text.c_str(), &end);
  // strtod also reads hexadecimal ("0x10" is 16, "0x1p-3" is 0.125): not a number a flag
  // means, so it is refused with the other malformed texts.
  const bool hexadecimal = text.find_first_of("xX") != std::string::npos;
  const bool range = errno == ERANGE;
  if (end != text.c_str() + text.size() || hexadecimal || (!range && !std::isfinite(x)))
    throw InputError(Cat(what, ": expected a finite number (got ", Quoted(raw), ")"));
  if (range && std::abs(x) >= DBL_MIN)  // overflow: strtod gives ±HUGE_VAL
    throw InputError(Cat(what,
                         ": expected a finite number of magnitude at most 1.7976931348623157e+308 (got ",
                         Quoted(raw), ")"));
  // Underflow: strtod gives a subnormal number or 0 for a text that is not 0. Refused with
  // the range, so that "4.9e-324" is not read as 0 or as a number no flag can use.
  if (range)
    throw InputError(Cat(what, ": ", Quoted(raw),
                         " is too small to represent: give 0 or a number of magnitude "
                         ">= 2.2250738585072014e-308"));
  return x;
}

long long ParseInt(const std::string& raw, const std::string& what) {
  const std::string text = Trim(raw);
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw InputError(Cat(what, ": expected an integer (got ", Quoted(raw), ")"));
  return x;
}

std::uint64_t ParseUint64(const std::string& raw, const std::string& what) {
  const std::string text = Trim(raw);
  char* end = nullptr;
  errno = 0;
  if (text.empty() || text[0] == '-')
    throw InputError(Cat(what, ": expected a non-negative integer (got ", Quoted(raw), ")"));
  const unsigned long long x = std::strtoull(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE)
    throw InputError(Cat(what, ": expected a non-negative integer (got ", Quoted(raw), ")"));
  return x;
}

std::vector<double> ParseDoubleList(const std::string& text, const std::string& what) {
  std::vector<double> out;
  for (const auto& part : Split(text, ',')) out.push_back(ParseDouble(part, what));
  return out;
}

std::string RoundTripText(double v) {
  char buf[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace rdfl
