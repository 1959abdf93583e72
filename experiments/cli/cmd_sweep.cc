// rdfl sweep: λ × P(w) × w_train × seeds grids, resumable, parallel, shardable.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/parse.h"
#include "core/plugin_loader.h"
#include "experiments/api/train_settings.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/interrupt.h"
#include "experiments/cli/sweep_flags.h"
#include "experiments/method/solver_settings.h"
#include "experiments/sweep/run_sweep.h"
#ifdef RDFL_HAVE_MPI
#include "experiments/sweep/mpi_sweep.h"
#endif

namespace rdfl::cli {

namespace {

void ParseShard(const std::string& text, SweepRunOptions* o) {
  const auto parts = Split(text, '/');
  if (parts.size() != 2) throw InputError(Cat("--shard: expected I/N, e.g. 0/4 (got ", Quoted(text), ")"));
  o->shard_index = static_cast<int>(ParseInt(parts[0], "--shard I"));
  o->shard_count = static_cast<int>(ParseInt(parts[1], "--shard N"));
  if (o->shard_count < 1 || o->shard_index < 0 || o->shard_index >= o->shard_count)
    throw InputError(Cat("--shard: expected I/N with 0 <= I < N (got ", Quoted(text), ")"));
}

std::string ManifestIni(const SweepDefinition& d, const TrainFlags& f, const std::string& methods,
                        const std::string& lambdas, const std::string& w_trains, const std::string& out) {
  std::ostringstream ini;
  // `out = .`: a config file's out is relative to the file's folder (config_paths.h), so
  // the manifest re-runs the sweep from any working folder.
  ini << "# rdfl sweep --config " << out << "/manifest.ini --resume   re-runs this sweep\n";
  ini << "domain = " << d.domain << "\n";
  for (const auto& kv : d.domain_options) ini << "domain-option = " << kv << "\n";
  ini << "methods = " << methods << "\n";
  if (!lambdas.empty()) ini << "lambda = " << lambdas << "\n";
  for (const auto& pw : d.pws) ini << "pw = " << pw.spec << "\n";
  ini << "pw-points = " << d.pws.front().points << "\npw-rule = " << ToString(d.pws.front().rule) << "\n";
  ini << "w-train = " << w_trains << "\n";
  for (const auto& pw : d.eval_pws) ini << "eval-pw = " << pw.spec << "\n";
  ini << "seeds = " << d.seeds << "\nseed = " << d.root_seed << "\n";
  ini << "restarts = " << d.base.restarts << "\niterations = " << d.base.adam.iterations << "\n";
  ini << "learning-rate = " << d.base.adam.learning_rate << "\ngrad-mode = " << f.grad_mode << "\n";
  // The solver settings that change results, where they differ from the defaults (as the
  // definition's "shared" records them, so a resume with other settings is refused).
  for (const auto kind : {SolverSetting::Kind::kPlanner, SolverSetting::Kind::kReuse})
    for (const auto& [flag, text] : NonDefaultSolverSettings(f.solver.options, kind))
      ini << flag << " = " << text << "\n";
  if (d.base.pw_schedule != PwSchedule::kFull)
    ini << "pw-schedule = " << ToString(d.base.pw_schedule) << "\n";
  ini << "policy = " << f.policy << "\nout = .\n";
  return ini.str();
}

// Parses the command line into the sweep; false if it only printed --help.
bool ParseSweep(const std::vector<std::string>& args, SweepDefinition* definition, SweepRunOptions* options,
                std::string* shard_text, bool* jobs_given, bool* dry_run = nullptr) {
  po::options_description desc(
      "rdfl sweep: train a grid of cells (methods × w_train × P(w) × λ × seeds × axes)");
  TrainFlags flags;
  std::string methods = "df,rdf,mle", seeds = "1", jobs, out, shard;
  std::vector<std::string> eval_pw, axis_texts;
  flags.Add(desc, /*pw_repeatable=*/true);
  desc.add_options()("methods", po::value(&methods)->default_value(methods),
                     "comma-separated subset of mle,df,rdf,true")(
      "seeds", po::value(&seeds)->default_value(seeds), "number of seeds per cell (derived from --seed)")(
      "axis", po::value(&axis_texts)->composing(),
      "sweep any train flag or domain option: NAME=V1,V2,… or NAME=LO:HI:N, e.g. tau=0.1,0.2 or "
      "domain.size=12,24 (repeatable; docs/sweeps.md); --domain takes a list D1,D2,…")(
      "jobs", po::value(&jobs), "cells run in parallel (default: the number of cores)")(
      "out", po::value(&out), "output folder (manifest, results.jsonl, results.csv); required")(
      "eval-pw", po::value(&eval_pw)->composing(),
      "extra P(w) regions every cell is also evaluated on (repeatable)")(
      "resume", po::bool_switch(), "finish the missing cells of an existing sweep in --out")(
      "shard", po::value(&shard), "run only slice I of N of the cells, I/N (e.g. a Slurm array task)")(
      "dry-run", po::bool_switch(), "print the number of cells and the first few, run nothing");
  po::variables_map vm;
  if (!Parse("sweep",
             "--domain D --out DIR [--lambda 0,1,10] [--pw SPEC ...] [--w-train 0.25,0.75] [--seeds N] "
             "[--axis NAME=V1,V2 ...]",
             desc, args, &vm))
    return false;
  if (dry_run) *dry_run = vm["dry-run"].as<bool>();
  if (out.empty() && !vm["dry-run"].as<bool>())
    throw InputError("the option '--out' is required but missing (see `rdfl sweep --help`)");
  SweepDefinition& d = *definition;
  d.axes = CommandLineAxes(axis_texts, vm, &flags, &methods);
  if (d.axes.empty()) {
    std::string w_trains;
    d = ResolveSweepDefinition(flags, methods, seeds, eval_pw, &w_trains);
    options->manifest_ini = ManifestIni(d, flags, methods, flags.lambda, w_trains, out);
  } else {
    ResolveSweepVariants(flags, methods, seeds, eval_pw, &d);
    d.Validate();  // two values that resolve to the same settings ("0.1" and "0.10")
    options->manifest_ini = AxesManifestIni(vm, out);
  }
  SweepRunOptions& o = *options;
  o.out_dir = out;
  o.resume = vm["resume"].as<bool>();
  o.jobs = jobs.empty() ? std::max(1u, std::thread::hardware_concurrency())
                        : ParsePositiveInt(jobs, "--jobs", 1, 4096);
  if (!shard.empty()) ParseShard(shard, &o);
  *shard_text = shard;
  *jobs_given = !jobs.empty();
  return true;
}

void PrintSummary(const SweepRunOptions& o, const std::string& shard, const SweepSummary& s) {
  std::cout << "sweep " << o.out_dir << ": " << s.total << " cells"
            << (o.shard_count > 1 ? Cat(" in shard ", shard) : "") << ", " << s.skipped << " already done, "
            << s.ran << " run now";
  if (s.elsewhere > 0) std::cout << ", " << s.elsewhere << " by other processes";
  if (s.running_elsewhere > 0)
    std::cout << ", " << s.running_elsewhere << " still running in other processes";
}

std::string ShellQuote(const std::string& s) {
  if (!s.empty() &&
      s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789/._-+=:,") ==
          std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// SIGINT / SIGTERM during a sweep: finished rows are already on disk (each is appended
// and fsync'ed as its cell ends), so the handler only says how far the sweep got and how
// to finish it, then exits with 128 + the signal's number (experiments/cli/interrupt.h).
std::atomic<int> g_cells_done{0};

std::string ProgramPath() {
  char path[4096];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  return n > 0 ? std::string(path, static_cast<std::size_t>(n)) : std::string("rdfl");
}

void InstallInterruptMessage(const SweepDefinition& d, SweepRunOptions* o, const std::string& shard,
                             int total) {
  const std::string lead = ::isatty(2) ? "\n" : "";
  auto head = [&](const char* signal) { return Cat(lead, "rdfl sweep: interrupted by ", signal, " after "); };
  std::string resume = ShellQuote(ProgramPath());
  const std::string plugin = PluginOrigin(d.variants.empty() ? d.domain : d.variants.front().domain);
  if (!plugin.empty()) resume += " --plugin " + ShellQuote(plugin);
  resume += " sweep --config " + ShellQuote(o->out_dir + "/manifest.ini") + " --resume";
  if (o->shard_count > 1) resume += " --shard " + shard;
  const std::string tail = Cat(" of ", total, " cells", o->shard_count > 1 ? " of this shard" : "",
                               " (finished rows are kept in ", o->out_dir, "); resume with: ", resume, "\n");
  o->cells_done = &g_cells_done;
  ExitOnInterrupt(head("SIGINT"), head("SIGTERM"), tail, &g_cells_done);
}

// `--dry-run`: the cells the sweep (or this shard) would run, the first few of them in
// canonical order, and nothing touched.
void PrintDryRun(const SweepDefinition& d, const SweepRunOptions& o, const std::string& shard) {
  constexpr int kShown = 10;
  std::vector<SweepCell> cells;
  for (auto& c : EnumerateCells(d))
    if (c.index % o.shard_count == o.shard_index) cells.push_back(std::move(c));
  std::cout << "sweep --dry-run: " << cells.size() << " cells"
            << (o.shard_count > 1 ? Cat(" in shard ", shard) : "")
            << (d.variants.empty() ? "" : Cat(" (", d.variants.size(), " axis combinations)"))
            << "; nothing was run or written\n";
  for (std::size_t i = 0; i < cells.size() && i < static_cast<std::size_t>(kShown); ++i) {
    const SweepCell& c = cells[i];
    const SweepDefinition& v = d.VariantOf(c);
    std::cout << "  cell " << c.index << " " << c.key << ": domain=" << v.domain;
    if (v.axis_values.is_object())
      for (const auto& [name, value] : v.axis_values.items())
        if (name != "domain") std::cout << " " << name << "=" << value.get<std::string>();
    std::cout << " method=" << ToString(c.method);
    if (c.method == Method::kRdf) std::cout << " lambda=" << c.lambda;
    std::cout << " w_train=" << FormatPreference(c.settings.w_train) << " pw=" << c.settings.pw.spec
              << " seed_index=" << c.seed_index << "\n";
  }
  if (cells.size() > static_cast<std::size_t>(kShown))
    std::cout << "  … and " << cells.size() - kShown << " more\n";
}

// The cells of this shard, without touching the folder (for the interrupt message).
int ShardCells(const SweepDefinition& d, const SweepRunOptions& o) {
  int n = 0;
  for (const auto& c : EnumerateCells(d)) n += c.index % o.shard_count == o.shard_index ? 1 : 0;
  return n;
}

}  // namespace

int RunSweep(const std::vector<std::string>& args) {
  SweepDefinition d;
  SweepRunOptions o;
  std::string shard;
  bool jobs_given = false;
  // A dry run only parses and enumerates, in one process (under mpirun too).
  if (std::find(args.begin(), args.end(), "--dry-run") != args.end()) {
    bool dry_run = false;
    if (!ParseSweep(args, &d, &o, &shard, &jobs_given, &dry_run)) return 0;
    PrintDryRun(d, o, shard);
    return 0;
  }
#ifdef RDFL_HAVE_MPI
  // Under mpirun / srun with more than one rank, the cells are spread over the ranks
  // (experiments/sweep/mpi_sweep.h); with one rank, or without a launcher, this is the
  // single-process sweep.
  if (StartedByMpiLauncher()) {
    MpiSession mpi;
    if (mpi.size() > 1) {
      MpiSweepCallbacks callbacks;
      callbacks.prepare = [&](SweepDefinition* definition, SweepRunOptions* options) {
        if (!ParseSweep(args, definition, options, &shard, &jobs_given)) return false;
        if (jobs_given && options->jobs > 1)
          throw InputError(Cat("--jobs: under MPI every rank runs one cell at a time (got --jobs ",
                               options->jobs, " on ", mpi.size(),
                               " ranks); start more ranks, and use --threads for the w grid "
                               "within a cell"));
        options->jobs = 1;
        o = *options;
        return true;
      };
      callbacks.report = [&](const SweepSummary& s, int ranks) {
        PrintSummary(o, shard, s);
        std::cout << " (" << ranks << " MPI ranks)\n";
      };
      return RunSweepOverMpi(mpi, callbacks);
    }
  }
#else
  // Without MPI, R copies under mpirun would each run the whole sweep into one folder.
  if (const char* size = std::getenv("OMPI_COMM_WORLD_SIZE"); size && std::string(size) != "1")
    throw InputError(
        Cat("this rdfl was built without MPI but runs as one of ", size,
            " mpirun ranks: rebuild with libopenmpi-dev installed (RDFL_WITH_MPI), or run one process "
            "with --jobs / --shard I/N"));
#endif
  if (!ParseSweep(args, &d, &o, &shard, &jobs_given)) return 0;
  InstallInterruptMessage(d, &o, shard, ShardCells(d, o));
  const SweepSummary s = rdfl::RunSweep(d, o);
  PrintSummary(o, shard, s);
  std::cout << "\n";
  return 0;
}

}  // namespace rdfl::cli
