#include "experiments/cli/sweep_flags.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/cli/sweep_axes.h"
#include "experiments/method/method_settings.h"
#include "experiments/sweep/input_fingerprint.h"

namespace rdfl::cli {

namespace {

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

}  // namespace

// One sweep without axes (or one variant of a sweep with axes) from the flags: the domain's
// defaults, then the lists of the shorthand axes.
SweepDefinition ResolveSweepDefinition(const TrainFlags& flags, const std::string& methods,
                                       const std::string& seeds, const std::vector<std::string>& eval_pw,
                                       std::string* w_trains_text) {
  auto domain = flags.solver.MakeDecisionDomain();  // either planner family
  const DomainDefaults defaults = domain->defaults();
  const std::string lambdas = flags.lambda,
                    w_trains = flags.w_train.empty() ? defaults.w_train : flags.w_train;
  // Resolve the shared settings with the first λ and w_train, then the lists.
  TrainFlags first = flags;
  first.lambda = lambdas.empty() ? "" : Split(lambdas, ',').front();
  first.w_train = Split(w_trains, ',').front();
  SweepDefinition d;
  d.base = first.Resolve(*domain, Method::kRdf);  // each cell: ForMethod (sweep_definition.cc)
  d.domain = flags.solver.domain;
  d.domain_options = flags.solver.domain_options;
  for (const auto& m : Split(methods, ',')) d.methods.push_back(ParseMethod(Trim(m), "--methods"));
  CheckFlagsApplyToMethods(d.base, d.methods);
  // Refused here, not when the first True cell runs after the others have trained.
  if (std::find(d.methods.begin(), d.methods.end(), Method::kTrue) != d.methods.end() &&
      !domain->has_true_model())
    throw InputError(Cat("--methods true: domain ", Quoted(flags.solver.domain),
                         " has no true model to plan with (its truth is a simulator); leave true out"));
  d.lambdas = {defaults.lambda};
  if (!lambdas.empty()) {
    d.lambdas.clear();
    for (const auto& l : Split(lambdas, ',')) d.lambdas.push_back(ParseLambda(l, "--lambda"));
  }
  for (std::size_t i = 0; i < std::max<std::size_t>(1, flags.pw.pw.size()); ++i)
    d.pws.push_back(flags.pw.Resolve(defaults, domain->num_bases(), &d.base.w_train, i));
  for (const auto& w : Split(w_trains, ','))
    d.w_trains.push_back(ParsePreference(w, domain->num_bases(), "--w-train"));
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

// The variants of a sweep with axes, every one resolved (so every value is parsed and
// validated by its flag's own parser) before anything runs. Each value is first tried
// alone (on the first domain), so that an error names the one value at fault.
void ResolveSweepVariants(const TrainFlags& flags, const std::string& methods, const std::string& seeds,
                          const std::vector<std::string>& eval_pw, SweepDefinition* d) {
  const auto& axes = d->axes;
  const bool domains = axes.front().name == "domain";  // several --domain: always the first axis
  // Counted before any combination is built (two 10 000-value ranges would build 10⁸).
  long long combinations = 1;
  std::string sizes;
  for (const auto& a : axes) {
    combinations *= static_cast<long long>(a.values.size());
    sizes += Cat(sizes.empty() ? "" : " × ", a.values.size(), " (", a.name, ")");
    if (combinations > kMaxAxisCombinations)
      throw InputError(Cat("--axis: ", sizes, a.name == axes.back().name ? "" : " × …",
                           " values are more than ", kMaxAxisCombinations,
                           " combinations; give fewer values or split the sweep"));
  }
  for (std::size_t a = 0; a < axes.size(); ++a)
    for (std::size_t v = 0; v < axes[a].values.size(); ++v) {
      std::vector<int> one(axes.size(), -1);
      if (domains) one[0] = 0;
      one[a] = static_cast<int>(v);
      try {
        ResolveSweepDefinition(WithAxisValues(flags, axes, one), methods, seeds, eval_pw);
      } catch (const InputError& e) {
        throw InputError(Cat("--axis ", axes[a].name, "=", axes[a].values[v], ": ", e.what()));
      }
    }
  // The cells of all combinations, estimated from the first before the others are built.
  const long long first_cells = CellCount(ResolveSweepDefinition(
      WithAxisValues(flags, axes, std::vector<int>(axes.size(), 0)), methods, seeds, eval_pw));
  if (first_cells * combinations > kMaxSweepCells)
    throw InputError(Cat("sweep: about ", first_cells * combinations, " cells (", first_cells, " × ",
                         combinations, " axis combinations) are more than ", kMaxSweepCells,
                         " in one sweep; use fewer --seeds or axis values, or split the sweep"));
  std::vector<int> at(axes.size(), 0);
  for (bool more = true; more;) {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t a = 0; a < axes.size(); ++a)
      values[axes[a].name] = axes[a].values[static_cast<std::size_t>(at[a])];
    try {
      d->variants.push_back(ResolveSweepDefinition(WithAxisValues(flags, axes, at), methods, seeds, eval_pw));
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

}  // namespace rdfl::cli
