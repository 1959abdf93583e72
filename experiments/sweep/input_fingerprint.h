#pragma once
// The content of what a sweep's cells read besides their settings, so that a resume
// cannot mix rows computed from other inputs under the same names: an edited
// rewards.mtx, a rebuilt plugin. Goes into the manifest and every cell key
// (SweepDefinition::inputs); a changed input makes --resume refuse, naming the file.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rdfl {

// {"plugin": {"api_version": V, "content": H}} when `domain` comes from a plugin, and
// {"options": {KEY: H}} or {"options": {KEY: {FILE: H, …}}} for every domain option
// whose value names an existing file or folder (every regular file directly in it).
// H is "fnv1a64:" and 16 hex digits of the file's bytes. Null when there is nothing.
nlohmann::json DomainInputs(const std::string& domain, const std::vector<std::string>& domain_options);

// The content hash of one file, "fnv1a64:…"; throws InputError naming `what` if unreadable.
std::string FileContentHash(const std::string& path, const std::string& what);

}  // namespace rdfl
