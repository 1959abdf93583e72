#pragma once
// `--help` text for every command: each flag with a value name (SPEC, N, X, …) instead of
// Boost's `arg`, its default, and its description wrapped under it; with `--domain D` on
// the same line, the domain's resolved defaults too. Also the table of renamed flags, so
// an old spelling gets a one-line pointer to the new one instead of "unknown option".
#include <boost/program_options.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "core/domain.h"
#include "core/lqr_domain.h"

namespace rdfl::cli {

// The placeholder shown after `--flag` in help (e.g. "SPEC" for --pw).
std::string ValueName(const std::string& flag);

// The caption of `desc`, then its options and those of `more` (may be null).
void PrintHelp(std::ostream& out, const std::string& usage,
               const boost::program_options::options_description& desc,
               const boost::program_options::options_description* more = nullptr);

// The domain's resolved defaults, one "key = value" per line (for `--help --domain D` and
// `rdfl domains --defaults`): the train defaults, γ, τ, sizes and the model's θ box.
std::string DescribeDefaults(const Domain& domain);
std::string DescribeDefaults(const LqrDomain& domain);

// Throws InputError naming the new spelling if `args` uses a renamed flag of `command`.
void RefuseRenamedFlags(const std::string& command, const std::vector<std::string>& args);

}  // namespace rdfl::cli
