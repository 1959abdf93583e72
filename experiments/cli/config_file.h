#pragma once
// --config FILE: flags read from an INI file, `key = value` per line, keys are the long
// flag names (repeatable flags may repeat, `#` starts a comment). Flags given on the
// command line win, also for repeatable flags, which would otherwise be merged.
#include <boost/program_options.hpp>
#include <istream>
#include <set>
#include <string>

namespace rdfl::cli {

// Parses `in` (read from `path`, named in messages) against `options` and stores every
// option not in `given_on_command_line` into `vm`. Throws InputError, one line naming
// the file, for an unknown key, a line without `=`, a repeated single-valued key, an
// empty value, a NUL byte or a value of the wrong type. Reads text only: the values are validated by the
// commands.
void StoreConfigFile(std::istream& in, const std::string& path,
                     const boost::program_options::options_description& options,
                     const std::set<std::string>& given_on_command_line,
                     boost::program_options::variables_map* vm);

// The text of a --config file. Throws InputError, one line naming the file, when it cannot
// be read, is not a regular file (a directory) or is larger than kMaxConfigBytes.
constexpr long long kMaxConfigBytes = 1 << 20;
std::string ReadConfigText(const std::string& path);

// An empty value is input, not absence (`--out ''` must not mean "no output" or "/"):
// throws InputError naming the flag (or, with `where` = "--config 'F'", the key).
void RefuseEmptyValues(const boost::program_options::parsed_options& parsed, const std::string& where = "");

// Boost.Program_options 1.74 formats its error messages by replacing placeholders such as
// %canonical_option% in a loop that never ends when the replacement contains the
// placeholder itself: `rdfl train --%canonical_option%` would hang. Every flag, value and
// config text goes through this first; any `%name%` (lower-case letters and '_') throws
// InputError naming `where`.
void RefuseFormatPlaceholders(const std::string& text, const std::string& where);

}  // namespace rdfl::cli
