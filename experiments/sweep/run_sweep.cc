#include "experiments/sweep/run_sweep.h"

#include <dirent.h>
#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <set>

#include "core/error.h"
#include "core/registry.h"
#include "experiments/io/file_output.h"
#include "experiments/io/json_io.h"
#include "experiments/method/basis_returns.h"
#include "experiments/method/decision_domain.h"
#include "experiments/method/mo_metrics.h"
#include "experiments/method/parallel.h"
#include "experiments/method/regret_json.h"
#include "experiments/method/result_json.h"
#include "experiments/sweep/definition_cells.h"
#include "experiments/sweep/progress.h"
#include "experiments/sweep/results_store.h"
#include "experiments/sweep/row_schema.h"

namespace rdfl {

namespace {

bool FileExists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

constexpr const char* kManifest = "manifest.json";
constexpr const char* kManifestIni = "manifest.ini";

// The files rdfl writes atomically into a sweep folder (their temporaries are strays).
const std::vector<std::string>& SweepFiles() {
  static const std::vector<std::string> files = {kManifest, kManifestIni, ResultsStore::kJsonl,
                                                 ResultsStore::kCsv};
  return files;
}

// A folder without a manifest becomes a sweep only if it holds nothing but what a
// sweep starting in it leaves before its manifest exists (the lock, the claims, the
// temporaries of a manifest write that a kill interrupted): rdfl never writes into a
// user's folder, and never adds rows to results of unknown origin.
void CheckNotSomethingElse(const std::string& dir) {
  if (FileExists(dir + "/" + ResultsStore::kJsonl))
    throw InputError(
        Cat("--out: '", dir, "' holds ", ResultsStore::kJsonl, " but no ", kManifest,
            ", so its rows cannot be checked against this sweep; restore the manifest or choose a new "
            "folder"));
  DIR* d = ::opendir(dir.c_str());
  if (!d) throw InputError(Cat("--out: cannot read the folder '", dir, "'"));
  std::string other;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name == "." || name == ".." || name == FolderLock::kFileName || name == CellClaims::kFolderName ||
        IsTemporaryOf(name, kManifest) || IsTemporaryOf(name, kManifestIni))
      continue;
    other = name;
    break;
  }
  ::closedir(d);
  if (!other.empty())
    throw InputError(Cat("--out: '", dir, "' is not empty and holds no sweep (it has '", other,
                         "'); choose a new or empty folder"));
}

// With the folder lock held: writes the manifest of a new sweep, or checks it against
// the saved one (the --resume rules).
void CheckManifest(const SweepDefinition& definition, const SweepRunOptions& options) {
  const std::string path = options.out_dir + "/" + kManifest, ini = options.out_dir + "/" + kManifestIni;
  const nlohmann::json current = definition.ToJson();
  if (!FileExists(path)) {
    CheckNotSomethingElse(options.out_dir);
    WriteFileAtomic(path,
                    nlohmann::json{{"definition", current}, {"git_commit", GitCommit()}}.dump(2) + "\n");
    WriteFileAtomic(ini, options.manifest_ini);
    return;
  }
  if (!options.joins_existing())
    throw InputError(Cat("--out: '", options.out_dir,
                         "' already holds a sweep; add --resume to finish it, or choose "
                         "another folder"));
  const nlohmann::json saved = ReadManifestDefinition(options.out_dir, /*required=*/true);
  const auto diffs = DefinitionDifferences(saved, current);
  if (!diffs.empty()) {
    std::string list;
    for (const auto& d : diffs) list += (list.empty() ? "" : "; ") + d;
    throw InputError(Cat("--resume: the sweep's definition has changed since '", path, "' was written (",
                         list, "); use a new --out folder or the original flags (", ini, ")"));
  }
  if (!FileExists(ini)) WriteFileAtomic(ini, options.manifest_ini);  // a kill between the two writes
}

// Every row must be a cell of this sweep: a row of another sweep (or a hand-written one)
// would otherwise be averaged into the figures.
void CheckRowsBelong(const ResultsStore& store, const std::vector<SweepCell>& cells, const std::string& dir,
                     const SweepDefinition& definition) {
  std::set<std::string> keys;
  for (const auto& c : cells) keys.insert(c.key);
  const auto rows = store.rows();
  // And each row's values are its cell's (sizes, finiteness: definition_cells.h), so that a
  // hand-edited row is refused here rather than skipped as finished and refused by plot.
  const auto expected = DefinitionCells(definition.ToJson(), dir + "/manifest.json");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (keys.count(rows[i]["key"].get<std::string>()))
      CheckRowAgainstCells(rows[i], expected, Cat(dir, "/", ResultsStore::kJsonl, ":", i + 1));
    const std::string key = rows[i]["key"];
    if (!keys.count(key))
      throw InputError(
          Cat(dir, "/", ResultsStore::kJsonl, ":", i + 1, ": cell ", key,
              " is not a cell of this sweep (a row of another sweep, or an edited file); remove the "
              "line or use a new --out folder"));
  }
}

// per_w with each test preference's per-basis returns V (basis_returns.h), and the
// expected utility of the set of policies planned at the test preferences (mo_metrics.h).
void AddMultiObjective(const DecisionDomain& domain, const TrainSettings& s, const TrainResult& r,
                       nlohmann::json* row) {
  const Quadrature q = MakeQuadrature(s.pw, &s.w_train);
  nlohmann::json per_w = ToJson(r.test)["per_w"];
  std::vector<Eigen::VectorXd> returns, w;
  for (std::size_t i = 0; i < r.test.per_w.size(); ++i) {
    returns.push_back(domain.DeployedBasisReturns(r.theta, r.test.per_w[i].w, s.evaluation));
    w.push_back(r.test.per_w[i].w);
    per_w[i]["V"] = ToJson(returns.back());
  }
  (*row)["per_w"] = per_w;
  (*row)["EUM"] = ExpectedUtility(returns, w, q.weights);
}

}  // namespace

SweepPlan PrepareSweep(const SweepDefinition& definition, const SweepRunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 || options.shard_index >= options.shard_count)
    throw InputError(Cat("--shard: expected I/N with 0 <= I < N (got ", options.shard_index, "/",
                         options.shard_count, ")"));
  if (options.jobs < 1) throw InputError("--jobs: must be >= 1");
  SweepPlan plan;
  plan.cells = EnumerateCells(definition);  // refuses duplicate axis values before any file is touched
  // Validate every domain (either planner family) and its options before any work.
  const auto probe = [](const SweepDefinition& d) {
    DomainConfig config;
    for (const auto& kv : d.domain_options) config.Set(kv);
    CreateDecisionDomain(d.domain, config);
  };
  if (definition.variants.empty()) probe(definition);
  for (const auto& v : definition.variants) probe(v);
  CreateFolders(options.out_dir);
  auto lock = std::make_shared<FolderLock>(options.out_dir);
  {
    std::lock_guard<FolderLock> held(*lock);
    CheckManifest(definition, options);
    RemoveStrayTemporaries(options.out_dir, SweepFiles(), false);  // no live writer: we hold the lock
    plan.store = std::make_unique<ResultsStore>(options.out_dir, lock);
  }
  CheckRowsBelong(*plan.store, plan.cells, options.out_dir, definition);
  for (const auto& c : plan.cells) {
    if (c.index % options.shard_count != options.shard_index) continue;
    ++plan.summary.total;
    if (plan.store->Has(c.key))
      ++plan.summary.skipped;
    else
      plan.todo.push_back(static_cast<int>(&c - plan.cells.data()));
  }
  return plan;
}

nlohmann::json RunSweepCell(const SweepDefinition& sweep, const SweepCell& c) {
  const auto start = std::chrono::steady_clock::now();
  const SweepDefinition& definition = sweep.VariantOf(c);
  DomainConfig config;
  config.seed = c.seed;
  for (const auto& kv : definition.domain_options) config.Set(kv);
  auto domain = CreateDecisionDomain(definition.domain, config);
  TrainResult r;
  const std::string cell =
      Cat("sweep cell ", c.index, " (", ToString(c.method), ", seed index ", c.seed_index, ")");
  try {
    r = Train(*domain, c.settings);
  } catch (const NumericalError& e) {
    throw NumericalError(Cat(cell, ": ", e.what()));
  } catch (const InputError& e) {
    throw InputError(Cat(cell, ": ", e.what()));
  }
  nlohmann::json row = c.resolved;
  // The row says what ran, in a form any JSON reader reproduces exactly; the key stays the
  // hash of the definition as resolved (so these edits never change which cells exist):
  // λ only where it was used, τ as resolved, the 64-bit seed as a decimal string.
  if (c.method != Method::kRdf) row["lambda"] = nullptr;
  if (!(c.settings.objective.tau > 0)) row["shared"]["tau"] = domain->default_tau();
  row["seed"] = std::to_string(c.seed);
  row["basis_names"] = domain->basis_names();  // as train's JSON, for the figures' labels
  row["key"] = c.key;
  row["index"] = c.index;
  row["seed_index"] = c.seed_index;
  row["pw"] = c.settings.pw.spec;
  row["pw_points"] = c.settings.pw.points;
  row["pw_rule"] = ToString(c.settings.pw.rule);
  row["theta"] = r.theta ? ToJson(*r.theta) : nlohmann::json(nullptr);
  row["J_train"] = r.J_train;
  row["J_avg"] = r.test.J_avg;
  row["deployed"] = DeployedByPolicyJson(c.settings, r);
  AddMultiObjective(*domain, c.settings, r, &row);
  if (auto regret = RegretJson(*domain, r.theta, c.settings.pw, c.settings.w_train, c.settings.evaluation))
    row["regret"] = *regret;
  nlohmann::json regions = nlohmann::json::array();
  for (const auto& pw : definition.eval_pws) {
    nlohmann::json e = ToJson(
        EvaluateDeployed(*domain, r.theta, MakeQuadrature(pw, &c.settings.w_train), c.settings.evaluation));
    e["pw"] = pw.spec;
    if (auto regret = RegretJson(*domain, r.theta, pw, c.settings.w_train, c.settings.evaluation))
      e["regret"] = *regret;
    regions.push_back(e);
  }
  if (!definition.eval_pws.empty()) row["regions"] = regions;
  row["objective"] = std::isfinite(r.objective) ? nlohmann::json(r.objective) : nlohmann::json(nullptr);
  row["health"] = ToJson(r.health);
  row["improved"] = r.improved ? nlohmann::json(*r.improved) : nlohmann::json(nullptr);
  row["start_objective"] = r.improved ? nlohmann::json(r.start_objective) : nlohmann::json(nullptr);
  // What a researcher plots afterwards: the learning curve of the best restart and every
  // restart's final objective (empty for MLE and True, which do not optimise).
  row["history"] = r.history;
  row["restart_objectives"] = r.restart_objectives;
  row["pw_schedule"] = ToString(c.settings.pw_schedule);
  row["preference_solves"] = r.preference_solves;
  row["objective_full_rule"] = r.objective_full_rule && std::isfinite(*r.objective_full_rule)
                                   ? nlohmann::json(*r.objective_full_rule)
                                   : nlohmann::json(nullptr);
  row["schema"] = kSweepRowSchema;
  if (const std::string warning = TrainingWarning(c.settings, r); !warning.empty())
    std::cerr << "rdfl sweep: " << cell << ": " << warning << "\n";
  row["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Stamp(row);
  RequireFinite(row, cell);  // a NaN cell is a failure, never a row
  return row;
}

SweepSummary RunSweep(const SweepDefinition& definition, const SweepRunOptions& options) {
  SweepPlan plan = PrepareSweep(definition, options);
  SweepSummary summary = plan.summary;
  Progress progress("sweep", summary.total, summary.skipped);
  std::atomic<int> ran{0}, elsewhere{0};
  const auto publish = [&] {
    if (options.cells_done) *options.cells_done = summary.skipped + ran + elsewhere;
  };
  publish();
  // Passes over the missing cells until one claims nothing: a later pass takes over the
  // cells of a process that died while this one ran; cells that live processes claimed
  // are left to them.
  std::vector<int> pending = plan.todo;
  for (bool claimed_any = true; claimed_any && !pending.empty();) {
    std::atomic<bool> claimed{false};
    ParallelForDynamic(static_cast<int>(pending.size()), options.jobs, [&](int i, int) {
      const SweepCell& c = plan.cells[pending[i]];
      if (!plan.store->Claim(c.key)) {
        if (plan.store->Has(c.key)) ++elsewhere, publish();
        return;
      }
      claimed = true;
      if (plan.store->Append(RunSweepCell(definition, c))) ++ran;
      publish();
      progress.Tick(Cat(ToString(c.method), " cell ", c.index));
    });
    claimed_any = claimed;
    plan.store->Reload();
    std::vector<int> still;
    for (int i : pending)
      if (!plan.store->Has(plan.cells[i].key)) still.push_back(i);
    pending.swap(still);
  }
  progress.Finish();
  summary.ran = ran;
  summary.running_elsewhere = static_cast<int>(pending.size());
  summary.elsewhere = static_cast<int>(plan.todo.size()) - summary.ran - summary.running_elsewhere;
  return summary;
}

}  // namespace rdfl
