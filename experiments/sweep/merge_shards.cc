#include "experiments/sweep/merge_shards.h"

#include <dirent.h>
#include <limits.h>
#include <sys/stat.h>

#include <cstdlib>

#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/error.h"
#include "core/regular_file.h"
#include "experiments/io/file_output.h"
#include "experiments/io/json_io.h"
#include "experiments/sweep/cell_claims.h"
#include "experiments/sweep/definition_cells.h"
#include "experiments/sweep/folder_lock.h"
#include "experiments/sweep/results_store.h"
#include "experiments/sweep/sweep_completeness.h"
#include "experiments/sweep/sweep_definition.h"

namespace rdfl {

namespace {

std::string ReadText(const std::string& path) { return ReadRegularFile(path, Cat("merge: ", path)); }

bool IsNonEmptyFolder(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (!d) return false;
  bool any = false;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") any = true;
  }
  ::closedir(d);
  return any;
}

// The results of a row, where two runs of one cell must agree (wall time, commit and host
// may differ): the numbers a figure or table reads.
constexpr const char* kResultFields[] = {"theta",  "J_train", "J_avg",     "per_w",   "EUM",
                                         "regret", "regions", "objective", "history", "restart_objectives"};

struct Shard {
  std::string dir;
  nlohmann::json manifest;
  std::vector<nlohmann::json> rows;
};

Shard ReadShard(const std::string& dir) {
  Shard s{dir, nullptr, {}};
  const std::string path = dir + "/manifest.json";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(
        Cat("merge: '", dir, "' holds no sweep (no manifest.json); give sweep or shard folders"));
  try {
    s.manifest = {{"definition", ReadManifestDefinition(dir, /*required=*/true)}};
  } catch (const InputError& e) {
    throw InputError(Cat("merge: ", e.what()));
  }
  // A live process still computing cells of this folder would append rows the merge
  // never sees; they would be missing from OUT without anything saying why.
  const auto running = CellClaims::LiveOwners(dir);
  if (!running.empty())
    throw InputError(Cat("merge: '", dir, "' is still running (process ", running.front(),
                         " holds a claim there); merge when its sweep has finished"));
  s.rows = ResultsStore::ReadRows(dir);
  try {
    CompletenessOf(dir, s.rows);  // every row a cell of the definition, each once
  } catch (const InputError& e) {
    throw InputError(Cat("merge: ", e.what()));
  }
  return s;
}

// `path` absolute and without symbolic links; a missing tail is kept as written.
std::string ResolvedPath(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  std::string tail;
  for (;;) {
    char buffer[PATH_MAX];
    if (::realpath(path.c_str(), buffer)) return std::string(buffer) + tail;
    const auto slash = path.find_last_of('/');
    tail = "/" + (slash == std::string::npos ? path : path.substr(slash + 1)) + tail;
    path = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  }
}

// Refuses a shard folder given twice (however spelled: the same device and inode) and an
// output folder inside a shard (the merged sweep would be written into that shard).
void CheckFolders(const std::string& out, const std::vector<std::string>& dirs) {
  std::vector<std::pair<std::pair<dev_t, ino_t>, std::string>> seen;
  const std::string resolved_out = ResolvedPath(out);
  for (const auto& dir : dirs) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0) continue;  // ReadShard names it as missing
    for (const auto& [id, first] : seen)
      if (id == std::make_pair(st.st_dev, st.st_ino))
        throw InputError(Cat("merge: the shard folder '", dir, "' is given twice (also as '", first,
                             "'); give each shard once"));
    seen.push_back({{st.st_dev, st.st_ino}, dir});
    const std::string shard = ResolvedPath(dir);
    if (resolved_out == shard || resolved_out.rfind(shard + "/", 0) == 0)
      throw InputError(Cat("merge: the output folder '", out, "' is inside the shard folder '", dir,
                           "'; choose OUT outside every shard"));
  }
}

}  // namespace

MergeSummary MergeShards(const std::string& out, const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("merge: give the output folder and at least one shard folder");
  if (IsNonEmptyFolder(out))
    throw InputError(Cat("merge: the output folder '", out, "' is not empty; choose a new or empty folder"));
  CheckFolders(out, dirs);
  std::vector<Shard> shards;
  for (const auto& dir : dirs) shards.push_back(ReadShard(dir));
  const nlohmann::json& definition = shards.front().manifest.at("definition");
  for (const auto& s : shards) {
    const auto diffs = DefinitionDifferences(definition, s.manifest.at("definition"));
    if (diffs.empty()) continue;
    std::string list;
    for (std::size_t i = 0; i < diffs.size() && i < 3; ++i) list += (i ? "; " : "") + diffs[i];
    if (diffs.size() > 3) list += Cat("; and ", diffs.size() - 3, " more");
    throw InputError(Cat("merge: '", shards.front().dir, "' and '", s.dir,
                         "' are shards of different sweeps (", list,
                         "); merge only folders of one sweep definition"));
  }
  MergeSummary summary;
  summary.shards = static_cast<int>(shards.size());
  std::vector<nlohmann::json> merged;
  std::map<std::string, std::pair<std::size_t, std::string>> seen;  // key -> (row in merged, its shard)
  for (const auto& s : shards)
    for (const auto& row : s.rows) {
      const std::string key = row.at("key");
      const auto found = seen.find(key);
      if (found == seen.end()) {
        seen.emplace(key, std::make_pair(merged.size(), s.dir));
        merged.push_back(row);
        continue;
      }
      const nlohmann::json& first = merged[found->second.first];
      for (const char* field : kResultFields)
        if (first.value(field, nlohmann::json()) != row.value(field, nlohmann::json()))
          throw InputError(
              Cat("merge: cell ", key, " is in '", found->second.second, "' and '", s.dir,
                  "' with different results (field '", field,
                  "'); the shards were not run with the same rdfl and inputs, so merge only one of them"));
      ++summary.duplicates;
    }
  CreateFolders(out, "merge OUT");
  auto lock = std::make_shared<FolderLock>(out);
  std::unique_ptr<ResultsStore> store;
  {
    std::lock_guard<FolderLock> held(*lock);
    WriteFileAtomic(out + "/manifest.json", ReadText(shards.front().dir + "/manifest.json"));
    const std::string ini = shards.front().dir + "/manifest.ini";
    struct stat st {};
    if (::stat(ini.c_str(), &st) == 0) {
      // The first line says how to re-run the sweep: from OUT now, not from the shard.
      std::string text = ReadText(ini);
      if (text.rfind("# rdfl sweep --config ", 0) == 0)
        text = Cat("# rdfl sweep --config ", out, "/manifest.ini --resume   re-runs this sweep",
                   text.substr(text.find('\n')));
      WriteFileAtomic(out + "/manifest.ini", text);
    }
    store = std::make_unique<ResultsStore>(out, lock);
  }
  for (const auto& row : merged) store->Append(row);
  summary.cells = CompletenessOf(out, merged);
  return summary;
}

}  // namespace rdfl
