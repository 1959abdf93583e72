// rdfl sweep: λ × P(w) × w_train × seeds grids, resumable, parallel, shardable.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/parse.h"
#include "core/plugin_loader.h"
#include "experiments/cli/common.h"
#include "experiments/cli/sweep_axes.h"
#include "experiments/cli/train_settings.h"
#include "experiments/solver_settings.h"
#include "experiments/sweep/input_fingerprint.h"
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
  ini << "policy = " << f.policy << "\nout = .\n";
  return ini.str();
}

// One sweep without axes (or one variant of a sweep with axes) from the flags: the domain's
// defaults, then the lists of the shorthand axes.
SweepDefinition ResolveDefinition(const TrainFlags& flags, const std::string& methods,
                                  const std::string& seeds, const std::vector<std::string>& eval_pw,
                                  std::string* w_trains_text = nullptr) {
  auto domain = flags.solver.MakeDomain();
  const DomainDefaults defaults = domain->defaults();
  const std::string lambdas = flags.lambda,
                    w_trains = flags.w_train.empty() ? defaults.w_train : flags.w_train;
  // Resolve the shared settings with the first λ and w_train, then the lists.
  TrainFlags first = flags;
  first.lambda = lambdas.empty() ? "" : Split(lambdas, ',').front();
  first.w_train = Split(w_trains, ',').front();
  SweepDefinition d;
  d.base = first.Resolve(*domain, Method::kDf);
  d.domain = flags.solver.domain;
  d.domain_options = flags.solver.domain_options;
  for (const auto& m : Split(methods, ',')) d.methods.push_back(ParseMethod(Trim(m)));
  d.lambdas = {defaults.lambda};
  if (!lambdas.empty()) {
    d.lambdas.clear();
    for (const auto& l : Split(lambdas, ',')) d.lambdas.push_back(ParseLambda(l, "--lambda"));
  }
  for (std::size_t i = 0; i < std::max<std::size_t>(1, flags.pw.pw.size()); ++i)
    d.pws.push_back(flags.pw.Resolve(defaults, domain->problem().num_bases(), &d.base.w_train, i));
  for (const auto& w : Split(w_trains, ','))
    d.w_trains.push_back(ParsePreference(w, domain->problem().num_bases(), "--w-train"));
  for (const auto& spec : eval_pw) {
    PwOptions o = d.pws.front();
    o.spec = spec;
    MakeQuadrature(o, &d.base.w_train);
    d.eval_pws.push_back(o);
  }
  d.seeds = ParsePositiveInt(seeds, "--seeds", 1, 1000000);
  d.root_seed = flags.solver.Seed();
  d.inputs = DomainInputs(d.domain, d.domain_options);
  if (w_trains_text) *w_trains_text = w_trains;
  return d;
}

// The flags with axis a's value at[a] set, in axis order (none where at[a] < 0).
TrainFlags WithAxisValues(TrainFlags flags, const std::vector<SweepAxis>& axes, const std::vector<int>& at) {
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (at[a] < 0) continue;
    const std::string& value = axes[a].values[static_cast<std::size_t>(at[a])];
    if (axes[a].name == "domain")
      flags.solver.domain = value;
    else
      ApplyAxisValue(axes[a].name, value, &flags);
  }
  return flags;
}

// The variants of a sweep with axes, every one resolved (so every value is parsed and
// validated by its flag's own parser) before anything runs. Each value is first tried
// alone (on the first domain), so that an error names the one value at fault.
void ResolveVariants(const TrainFlags& flags, const std::string& methods, const std::string& seeds,
                     const std::vector<std::string>& eval_pw, SweepDefinition* d) {
  const auto& axes = d->axes;
  const bool domains = axes.front().name == "domain";  // several --domain: always the first axis
  for (std::size_t a = 0; a < axes.size(); ++a)
    for (std::size_t v = 0; v < axes[a].values.size(); ++v) {
      std::vector<int> one(axes.size(), -1);
      if (domains) one[0] = 0;
      one[a] = static_cast<int>(v);
      try {
        ResolveDefinition(WithAxisValues(flags, axes, one), methods, seeds, eval_pw);
      } catch (const InputError& e) {
        throw InputError(Cat("--axis ", axes[a].name, "=", axes[a].values[v], ": ", e.what()));
      }
    }
  std::vector<int> at(axes.size(), 0);
  for (bool more = true; more;) {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t a = 0; a < axes.size(); ++a)
      values[axes[a].name] = axes[a].values[static_cast<std::size_t>(at[a])];
    try {
      d->variants.push_back(ResolveDefinition(WithAxisValues(flags, axes, at), methods, seeds, eval_pw));
    } catch (const InputError& e) {
      std::string label;
      for (const auto& [name, value] : values.items())
        label += Cat(label.empty() ? "" : ", ", name, "=", value.get<std::string>());
      throw InputError(Cat("--axis (", label, "): ", e.what()));
    }
    d->variants.back().axis_values = values;
    more = false;  // the next combination, the last axis fastest
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++at[a] < static_cast<int>(axes[a].values.size())) {
        more = true;
        break;
      }
      at[a] = 0;
    }
  }
}

// The axes of the command line: several --domain, then every --axis. A shorthand axis
// (lambda, w-train, methods) becomes its flag's list; an axis whose flag is also given is
// refused (one of the two values would be silently dropped).
std::vector<SweepAxis> CommandLineAxes(const std::vector<std::string>& texts, const po::variables_map& vm,
                                       TrainFlags* flags, std::string* methods) {
  std::vector<SweepAxis> axes;
  if (flags->solver.domain.find(',') != std::string::npos) {
    SweepAxis domains{"domain", {}};
    for (const auto& name : Split(flags->solver.domain, ',')) {
      if (Trim(name).empty())
        throw InputError(Cat("--domain: empty name in ", Quoted(flags->solver.domain), "; give D1,D2,…"));
      if (std::find(domains.values.begin(), domains.values.end(), Trim(name)) != domains.values.end())
        throw InputError(Cat("--domain: '", Trim(name), "' is given twice"));
      domains.values.push_back(Trim(name));
    }
    axes.push_back(domains);
  }
  const auto given = [&](const std::string& flag) { return vm.count(flag) && !vm[flag].defaulted(); };
  for (const auto& text : texts) {
    SweepAxis axis = ParseAxis(text);
    for (const auto& a : axes)
      if (a.name == axis.name)
        throw InputError(Cat("--axis ", axis.name, ": given twice; give its values once"));
    const std::string flag = axis.name.rfind("domain.", 0) == 0 ? "domain-option" : axis.name;
    bool conflict = given(flag);
    if (flag == "domain-option") {
      conflict = false;
      for (const auto& kv : flags->solver.domain_options)
        conflict = conflict || Trim(Split(kv, '=').front()) == axis.name.substr(7);
    }
    if (conflict)
      throw InputError(
          Cat("--axis ", axis.name, ": --", flag, " is given too; give the values once, in --axis"));
    std::string joined;
    for (const auto& v : axis.values) joined += (joined.empty() ? "" : ",") + v;
    if (axis.name == "lambda")
      flags->lambda = joined;
    else if (axis.name == "w-train")
      flags->w_train = joined;
    else if (axis.name == "methods")
      *methods = joined;
    else
      axes.push_back(axis);
  }
  return axes;
}

// manifest.ini of a sweep with axes: every flag as given (a config file's included), so that
// `--config DIR/manifest.ini --resume` resolves the same variants.
std::string AxesManifestIni(const po::variables_map& vm, const std::string& out) {
  static const std::set<std::string> run_only = {"config", "out", "resume", "shard", "jobs", "dry-run"};
  std::ostringstream ini;
  ini << "# rdfl sweep --config " << out << "/manifest.ini --resume   re-runs this sweep\n";
  for (const auto& [name, value] : vm) {
    if (value.defaulted() || run_only.count(name)) continue;
    if (const auto* text = boost::any_cast<std::string>(&value.value()))
      ini << name << " = " << *text << "\n";
    if (const auto* list = boost::any_cast<std::vector<std::string>>(&value.value()))
      for (const auto& item : *list) ini << name << " = " << item << "\n";
  }
  ini << "out = .\n";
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
    d = ResolveDefinition(flags, methods, seeds, eval_pw, &w_trains);
    options->manifest_ini = ManifestIni(d, flags, methods, flags.lambda, w_trains, out);
  } else {
    ResolveVariants(flags, methods, seeds, eval_pw, &d);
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
// to finish it, then exits with 128 + the signal's number. Everything the handler
// touches is prepared before it is installed; it calls only write(2) and _exit(2).
struct InterruptMessage {
  std::string head[2], tail;  // "...interrupted by SIGINT after ", " of N cells ...resume with: ...\n"
  std::atomic<int> done{0};
};
InterruptMessage g_interrupt;

void AppendNumber(char* buffer, std::size_t* at, int value) {
  char digits[12];
  int n = 0;
  do digits[n++] = static_cast<char>('0' + value % 10);
  while ((value /= 10) > 0 && n < 11);
  while (n > 0) buffer[(*at)++] = digits[--n];
}

extern "C" void OnInterrupt(int signal_number) {
  char buffer[4096];
  std::size_t at = 0;
  const std::string& head = g_interrupt.head[signal_number == SIGTERM ? 1 : 0];
  const std::string& tail = g_interrupt.tail;
  if (head.size() + tail.size() + 16 < sizeof buffer) {
    for (char c : head) buffer[at++] = c;
    AppendNumber(buffer, &at, g_interrupt.done.load());
    for (char c : tail) buffer[at++] = c;
    [[maybe_unused]] const ssize_t n = ::write(2, buffer, at);
  }
  ::_exit(128 + signal_number);
}

std::string ProgramPath() {
  char path[4096];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  return n > 0 ? std::string(path, static_cast<std::size_t>(n)) : std::string("rdfl");
}

void InstallInterruptMessage(const SweepDefinition& d, SweepRunOptions* o, const std::string& shard,
                             int total) {
  const std::string lead = ::isatty(2) ? "\n" : "";
  for (int k = 0; k < 2; ++k)
    g_interrupt.head[k] = Cat(lead, "rdfl sweep: interrupted by ", k == 0 ? "SIGINT" : "SIGTERM", " after ");
  std::string resume = ShellQuote(ProgramPath());
  const std::string plugin = PluginOrigin(d.variants.empty() ? d.domain : d.variants.front().domain);
  if (!plugin.empty()) resume += " --plugin " + ShellQuote(plugin);
  resume += " sweep --config " + ShellQuote(o->out_dir + "/manifest.ini") + " --resume";
  if (o->shard_count > 1) resume += " --shard " + shard;
  g_interrupt.tail = Cat(" of ", total, " cells", o->shard_count > 1 ? " of this shard" : "",
                         " (finished rows are kept in ", o->out_dir, "); resume with: ", resume, "\n");
  o->cells_done = &g_interrupt.done;
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) ::sigaction(sig, &action, nullptr);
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
