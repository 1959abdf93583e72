#pragma once
// Output paths in a --config file are relative to the file's folder, not to the working
// folder: `rdfl sweep --config runs/toy/manifest.ini --resume` works from anywhere (the
// manifest says `out = .`). Paths given on the command line stay relative to the
// working folder, as every shell user expects.
#include <boost/program_options.hpp>
#include <set>
#include <string>

namespace rdfl::cli {

// The keys whose values are output paths: out (train, compare, sweep, export), cache and
// docs (reproduce).
const std::set<std::string>& ConfigPathKeys();

// Rewrites, in `vm`, every relative path of ConfigPathKeys() that came from the config
// file at `config_path` (not from the command line, `given`, nor a default) to be
// relative to that file's folder. Call after StoreConfigFile, before po::notify.
void ResolveConfigPaths(const std::string& config_path, const std::set<std::string>& given,
                        boost::program_options::variables_map* vm);

}  // namespace rdfl::cli
