#include "experiments/sweep/run_sweep.h"

#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <iostream>

#include "core/error.h"
#include "core/registry.h"
#include "experiments/json_io.h"
#include "experiments/parallel.h"
#include "experiments/sweep/progress.h"
#include "experiments/sweep/results_store.h"

namespace rdfl {

namespace {

bool FileExists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

void CheckManifest(const SweepDefinition& definition, const SweepRunOptions& options) {
  const std::string path = options.out_dir + "/manifest.json";
  const nlohmann::json current = definition.ToJson();
  if (!FileExists(path)) {
    ::mkdir(options.out_dir.c_str(), 0755);
    WriteFileAtomic(path, nlohmann::json{{"definition", current}, {"git_commit", GitCommit()}}.dump(2) + "\n");
    WriteFileAtomic(options.out_dir + "/manifest.ini", options.manifest_ini);
    return;
  }
  if (!options.resume)
    throw InputError(Cat("--out: '", options.out_dir, "' already holds a sweep; add --resume to finish it, or choose "
                         "another folder"));
  std::ifstream in(path);
  nlohmann::json saved;
  try {
    saved = nlohmann::json::parse(in).at("definition");
  } catch (const nlohmann::json::exception&) {
    throw InputError(Cat(path, ": not a valid manifest"));
  }
  const auto diffs = DefinitionDifferences(saved, current);
  if (!diffs.empty()) {
    std::string list;
    for (const auto& d : diffs) list += (list.empty() ? "" : "; ") + d;
    throw InputError(Cat("--resume: the sweep's definition has changed since '", path, "' was written (", list,
                         "); use a new --out folder or the original flags (", options.out_dir, "/manifest.ini)"));
  }
}

}  // namespace

SweepPlan PrepareSweep(const SweepDefinition& definition, const SweepRunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 || options.shard_index >= options.shard_count)
    throw InputError(Cat("--shard: expected I/N with 0 <= I < N (got ", options.shard_index, "/", options.shard_count, ")"));
  if (options.jobs < 1) throw InputError("--jobs: must be >= 1");
  SweepPlan plan;
  plan.cells = EnumerateCells(definition);
  DomainConfig probe;  // validate the domain and its options before any work
  for (const auto& kv : definition.domain_options) probe.Set(kv);
  DomainRegistry::Global().Create(definition.domain, probe);
  CheckManifest(definition, options);
  plan.store = std::make_unique<ResultsStore>(options.out_dir);
  for (const auto& c : plan.cells) {
    if (c.index % options.shard_count != options.shard_index) continue;
    ++plan.summary.total;
    if (plan.store->Has(c.key)) ++plan.summary.skipped;
    else plan.todo.push_back(static_cast<int>(&c - plan.cells.data()));
  }
  return plan;
}

nlohmann::json RunSweepCell(const SweepDefinition& definition, const SweepCell& c) {
  const auto start = std::chrono::steady_clock::now();
  DomainConfig config;
  config.seed = c.seed;
  for (const auto& kv : definition.domain_options) config.Set(kv);
  auto domain = DomainRegistry::Global().Create(definition.domain, config);
  TrainResult r;
  const std::string cell = Cat("sweep cell ", c.index, " (", ToString(c.method), ", seed index ", c.seed_index, ")");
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
  if (!(c.settings.objective.tau > 0)) row["shared"]["tau"] = domain->problem().tau;
  row["seed"] = std::to_string(c.seed);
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
  row["per_w"] = ToJson(r.test)["per_w"];
  nlohmann::json regions = nlohmann::json::array();
  for (const auto& pw : definition.eval_pws) {
    nlohmann::json e = ToJson(EvaluateDeployed(*domain, r.theta, MakeQuadrature(pw, &c.settings.w_train),
                                               c.settings.evaluation));
    e["pw"] = pw.spec;
    regions.push_back(e);
  }
  if (!definition.eval_pws.empty()) row["regions"] = regions;
  row["objective"] = std::isfinite(r.objective) ? nlohmann::json(r.objective) : nlohmann::json(nullptr);
  row["health"] = ToJson(r.health);
  row["improved"] = r.improved ? nlohmann::json(*r.improved) : nlohmann::json(nullptr);
  row["start_objective"] = r.improved ? nlohmann::json(r.start_objective) : nlohmann::json(nullptr);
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
  ParallelForDynamic(static_cast<int>(plan.todo.size()), options.jobs, [&](int i, int) {
    const SweepCell& c = plan.cells[plan.todo[i]];
    plan.store->Append(RunSweepCell(definition, c));
    progress.Tick(Cat(ToString(c.method), " cell ", c.index));
  });
  progress.Finish();
  summary.ran = static_cast<int>(plan.todo.size());
  return summary;
}

}  // namespace rdfl
