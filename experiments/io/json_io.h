#pragma once
// JSON of vectors and preferences, finite checks, and atomic file output (a temporary file in the same
// folder, then rename), so an interrupted run never leaves a truncated result.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "core/preference.h"

namespace rdfl {

nlohmann::json ToJson(const Eigen::VectorXd& x);
nlohmann::json PreferenceJson(const Preference& w);  // a number for K = 2, else a list

// Every file rdfl writes goes through this: it creates the missing parent folders of `path`
// first (file_output.h); a failed open, write, fsync or rename is an
// InputError (exit 2) with the cause of that call (never a stale errno).
void WriteFileAtomic(const std::string& path, const std::string& contents);

// No silent garbage: throws NumericalError naming `where` and the JSON path (e.g.
// "/per_w/3/J") of the first NaN or infinity in `j`. Every result is checked with this
// before it is printed or written, also when the command prints text made of the same
// numbers.
void RequireFinite(const nlohmann::json& j, const std::string& where);

// Flushes std::cout and stdout and throws InputError (one line, with the cause) if any
// write to them failed: a full disk, `> /dev/full`, a closed stdout. main() calls it
// after every command, so no command can exit 0 with its output lost.
void FlushStdout();

}  // namespace rdfl
