#include "experiments/sweep/sweep_definition.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "core/error.h"
#include "core/parse.h"
#include "core/rng.h"
#include "experiments/io/json_io.h"
#include "experiments/method/method_settings.h"
#include "experiments/method/result_json.h"
#include "experiments/method/solver_settings.h"
#include "experiments/sweep/definition_cells.h"

namespace rdfl {

namespace {

nlohmann::json SharedSettingsJson(const TrainSettings& s) {
  return {{"restarts", s.restarts},
          {"iterations", s.adam.iterations},
          {"learning_rate", s.adam.learning_rate},
          {"grad_mode", ToString(s.objective.grad_mode)},
          {"tau", s.objective.tau},
          {"planner", ToString(s.objective.planner.method)},
          {"lu", ToString(s.objective.planner.lu)},
          {"tolerance", s.objective.planner.tolerance},
          {"policy", ToString(s.evaluation.policy)},
          {"delta", s.delta ? nlohmann::json(*s.delta) : nlohmann::json(nullptr)},
          {"dual_steps", s.dual_steps}};
}

// The optional training settings, recorded only when set, so that sweeps without them keep
// the keys (and the config hash) they had before these existed.
void AddOptionalTrainingSettings(const TrainSettings& s, nlohmann::json* j) {
  if (s.pw_tolerance) {
    (*j)["pw_tolerance"] = *s.pw_tolerance;
    (*j)["pw_reestimate_every"] = s.pw_reestimate_every;
  }
  if (s.anneal_tau) {
    (*j)["anneal_tau"] = *s.anneal_tau;
    (*j)["anneal_stages"] = s.anneal_stages;
  }
  if (s.pw_schedule != PwSchedule::kFull) (*j)["pw_schedule"] = ToString(s.pw_schedule);
}

// The shared settings with the reuse/Krylov solver settings that differ from the
// defaults (experiments/method/solver_settings.h): a sweep with the defaults keeps the keys it
// had before they were recorded, one with other values gets other keys.
nlohmann::json SharedSettingsWithSolverJson(const TrainSettings& s) {
  nlohmann::json j = SharedSettingsJson(s);
  AddOptionalTrainingSettings(s, &j);
  for (const auto& [flag, text] : NonDefaultSolverSettings(s.objective, SolverSetting::Kind::kReuse))
    j["solver"][flag] = text;
  return j;
}

nlohmann::json PwJson(const PwOptions& pw) {
  return {{"spec", pw.spec}, {"points", pw.points}, {"rule", ToString(pw.rule)}};
}

bool SameQuadrature(const Quadrature& a, const Quadrature& b) {
  return a.points == b.points && a.weights == b.weights;
}

// Refuses two entries of `pws` that are the same distribution: the same spec, or specs
// spelled differently whose quadratures (points and weights) agree for every w_train.
void DistinctDistributions(const std::vector<PwOptions>& pws, const std::vector<Preference>& w_trains,
                           const char* flag) {
  for (std::size_t i = 0; i < pws.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const PwOptions &a = pws[j], &b = pws[i];
      if (a.spec == b.spec && a.points == b.points && a.rule == b.rule)
        throw InputError(Cat(flag, ": '", a.spec, "' is given twice (values ", j + 1, " and ", i + 1, ")"));
      bool same = a.bases == b.bases && !w_trains.empty();
      for (std::size_t w = 0; same && w < w_trains.size(); ++w)
        same = SameQuadrature(MakeQuadrature(a, &w_trains[w]), MakeQuadrature(b, &w_trains[w]));
      if (same)
        throw InputError(Cat(flag, ": '", a.spec, "' and '", b.spec,
                             "' are the same P(w) (the same points and "
                             "weights); give each distribution once"));
    }
}

// A variant's settings with every domain option value that is a number written in one
// canonical way, so that "spacing=0.5" and "spacing=0.50" are seen to be the same cells.
// Only for the comparison: the keys keep the options as given.
std::string SettingsIdentity(const SweepDefinition& v) {
  nlohmann::json j = v.ToJson();
  nlohmann::json options = nlohmann::json::array();
  for (const auto& kv : CanonicalDomainOptions(v.domain_options)) {
    const auto eq = kv.find('=');
    std::string value = eq == std::string::npos ? "" : kv.substr(eq + 1);
    try {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", ParseDouble(value, "value"));
      value = buf;
    } catch (const InputError&) {  // not a number: compared as written
    }
    options.push_back(kv.substr(0, eq) + "=" + value);
  }
  j["domain_options"] = options;
  return j.dump();
}

}  // namespace

long long CellCount(const SweepDefinition& d) {
  if (!d.variants.empty()) {
    long long n = 0;
    for (const auto& v : d.variants) n += CellCount(v);
    return n;
  }
  long long per_combination = 0;  // one per method, one per λ for RDF
  for (Method m : d.methods)
    per_combination += m == Method::kRdf ? static_cast<long long>(d.lambdas.size()) : 1;
  return per_combination * static_cast<long long>(d.w_trains.size()) * static_cast<long long>(d.pws.size()) *
         d.seeds;
}

std::vector<std::string> CanonicalDomainOptions(const std::vector<std::string>& options) {
  std::vector<std::string> out;
  for (const auto& kv : options) {
    const auto eq = kv.find('=');
    out.push_back(eq == std::string::npos ? Trim(kv)
                                          : Trim(kv.substr(0, eq)) + "=" + Trim(kv.substr(eq + 1)));
  }
  std::sort(out.begin(), out.end());
  return out;
}

const SweepDefinition& SweepDefinition::VariantOf(const SweepCell& cell) const {
  return variants.empty() ? *this : variants.at(static_cast<std::size_t>(cell.variant));
}

std::string SweepDefinition::VariantLabel() const {
  std::string label;
  if (axis_values.is_object())
    for (const auto& [name, value] : axis_values.items())
      label += (label.empty() ? "" : ",") + name + "=" + value.get<std::string>();
  return label;
}

nlohmann::json SweepDefinition::ToJson() const {
  if (!variants.empty()) {
    // The axes say what was swept; each variant's resolved definition (keyed by its label, so
    // that a changed axis value shows as that variant's difference) says what the cells ran.
    nlohmann::json j;
    j["axes"] = nlohmann::json::array();
    for (const auto& a : axes) j["axes"].push_back({{"name", a.name}, {"values", a.values}});
    j["variants"] = nlohmann::json::object();
    for (const auto& v : variants) j["variants"][v.VariantLabel()] = v.ToJson();
    return j;
  }
  nlohmann::json j;
  j["domain"] = domain;
  j["domain_options"] = CanonicalDomainOptions(domain_options);
  if (!inputs.is_null() && !inputs.empty()) j["inputs"] = inputs;
  std::vector<std::string> m;
  for (Method x : methods) m.push_back(ToString(x));
  j["methods"] = m;
  j["lambdas"] = lambdas;
  nlohmann::json p = nlohmann::json::array();
  for (const auto& pw : pws) p.push_back(PwJson(pw));
  j["pws"] = p;
  nlohmann::json w = nlohmann::json::array();
  for (const auto& x : w_trains) w.push_back(PreferenceJson(x));
  j["w_trains"] = w;
  if (!eval_pws.empty()) {
    nlohmann::json e = nlohmann::json::array();
    for (const auto& pw : eval_pws) e.push_back(PwJson(pw));
    j["eval_pws"] = e;
  }
  j["seeds"] = seeds;
  if (first_seed != 0) j["first_seed"] = first_seed;
  j["root_seed"] = root_seed;
  j["shared"] = SharedSettingsWithSolverJson(base);
  return j;
}

void SweepDefinition::Validate() const {
  if (!variants.empty()) {
    std::map<std::string, std::string> seen;  // a variant's definition -> its label
    for (const auto& v : variants) {
      v.Validate();
      const auto [at, fresh] = seen.emplace(SettingsIdentity(v), v.VariantLabel());
      if (!fresh)
        throw InputError(Cat("--axis: '", at->second, "' and '", v.VariantLabel(),
                             "' are the same settings; give every axis value once"));
    }
    CheckCellCount(*this);
    return;
  }
  if (methods.empty()) throw InputError("--methods: give at least one of mle, df, rdf, true");
  if (pws.empty()) throw InputError("--pw: give at least one P(w) spec");
  if (w_trains.empty()) throw InputError("--w-train: give at least one training preference");
  if (seeds < 1) throw InputError(Cat("--seeds: must be >= 1 (got ", seeds, ")"));
  if (first_seed < 0) throw InputError(Cat("first seed index: must be >= 0 (got ", first_seed, ")"));
  bool rdf = false;
  for (Method m : methods) rdf = rdf || m == Method::kRdf;
  if (rdf && lambdas.empty()) throw InputError("--lambda: RDF cells need at least one λ");
  for (double l : lambdas) ValidateLambda(l);
  // Every axis value once: a repeated value would be the same cells twice.
  for (std::size_t i = 0; i < methods.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (methods[i] == methods[j])
        throw InputError(Cat("--methods: '", ToString(methods[i]), "' is given twice"));
  for (std::size_t i = 0; i < lambdas.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (lambdas[i] == lambdas[j])
        throw InputError(
            Cat("--lambda: ", lambdas[i], " is given twice (values ", j + 1, " and ", i + 1, ")"));
  for (std::size_t i = 0; i < w_trains.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (w_trains[i] == w_trains[j])
        throw InputError(Cat("--w-train: ", FormatPreference(w_trains[i]), " is given twice (values ", j + 1,
                             " and ", i + 1, ")"));
  DistinctDistributions(pws, w_trains, "--pw");
  DistinctDistributions(eval_pws, w_trains, "--eval-pw");
  CheckCellCount(*this);
}

void CheckCellCount(const SweepDefinition& d) {
  const long long cells = CellCount(d);
  if (cells > kMaxSweepCells)
    throw InputError(Cat("sweep: ", cells, " cells (methods and λ × w_train × P(w) × seeds",
                         d.variants.empty() ? "" : " × axis combinations", ") are more than ", kMaxSweepCells,
                         " in one sweep; use fewer --seeds or axis values, or split the sweep"));
}

namespace {

// Appends the cells of one variant (or of a sweep without axes), numbered on from `cells`.
void AppendCells(const SweepDefinition& d, int variant, std::vector<SweepCell>* cells_out) {
  std::vector<SweepCell>& cells = *cells_out;
  const nlohmann::json eval_pws = d.eval_pws.empty() ? nlohmann::json() : d.ToJson()["eval_pws"];
  for (Method m : d.methods) {
    // The settings this method trains with (ForMethod drops what applies to other methods
    // only), as its cells' keys and rows record them.
    const TrainSettings settings = ForMethod(d.base, m);
    const nlohmann::json shared = SharedSettingsWithSolverJson(settings);
    for (std::size_t wi = 0; wi < d.w_trains.size(); ++wi)
      for (std::size_t pi = 0; pi < d.pws.size(); ++pi) {
        const std::vector<double> lambdas = m == Method::kRdf ? d.lambdas : std::vector<double>{0.0};
        for (double lambda : lambdas)
          for (int s = d.first_seed; s < d.first_seed + d.seeds; ++s) {
            SweepCell c;
            c.index = static_cast<int>(cells.size());
            c.variant = variant;
            c.method = m;
            c.lambda = lambda;
            c.pw_index = static_cast<int>(pi);
            c.w_train_index = static_cast<int>(wi);
            c.seed_index = s;
            c.seed = DeriveSeed(d.root_seed, static_cast<std::uint64_t>(s));
            c.settings = settings;
            c.settings.lambda = lambda;
            c.settings.pw = d.pws[pi];
            c.settings.w_train = d.w_trains[wi];
            c.settings.seed = c.seed;
            c.resolved = {
                {"domain", d.domain},      {"domain_options", CanonicalDomainOptions(d.domain_options)},
                {"method", ToString(m)},   {"lambda", lambda},
                {"pw", PwJson(d.pws[pi])}, {"w_train", PreferenceJson(d.w_trains[wi])},
                {"seed", c.seed},          {"shared", shared}};
            if (!d.eval_pws.empty()) c.resolved["eval_pws"] = eval_pws;
            if (!d.inputs.is_null() && !d.inputs.empty()) c.resolved["inputs"] = d.inputs;
            // The swept values, as given: in the key (a setting the shared settings do not
            // record still makes its own cells) and in every row (results.csv `axes.NAME`).
            if (d.axis_values.is_object()) c.resolved["axes"] = d.axis_values;
            c.key = HashKey(c.resolved.dump());
            cells.push_back(std::move(c));
          }
      }
  }
}

}  // namespace

std::vector<SweepCell> EnumerateCells(const SweepDefinition& d) {
  d.Validate();
  std::vector<SweepCell> cells;
  if (d.variants.empty()) AppendCells(d, 0, &cells);
  for (std::size_t v = 0; v < d.variants.size(); ++v) AppendCells(d.variants[v], static_cast<int>(v), &cells);
  // Validate() refuses repeated axis values; this catches any other way two cells could
  // be one (a result would be "finished twice").
  std::map<std::string, int> seen;
  for (const auto& c : cells)
    if (!seen.emplace(c.key, c.index).second)
      throw InputError(Cat("sweep: cells ", seen[c.key], " and ", c.index, " have the same settings (key ",
                           c.key, "); give every axis value once"));
  return cells;
}

int CountCells(const nlohmann::json& definition) {
  return static_cast<int>(DefinitionCells(definition, "manifest.json").size());
}

std::vector<std::string> DefinitionDifferences(const nlohmann::json& before, const nlohmann::json& after) {
  // json::diff names array elements ("/domain_options/0", "/domain_options/-" for an
  // append, which no pointer resolves); a difference inside a list is shown as the
  // whole list, once, so the line says what the two definitions hold.
  std::vector<std::string> diffs;
  std::set<std::string> shown;
  for (const auto& op : nlohmann::json::diff(before, after)) {
    nlohmann::json::json_pointer ptr(op["path"].get<std::string>());
    for (auto p = ptr; !p.empty(); p = p.parent_pointer()) {
      const auto parent = p.parent_pointer();
      if ((before.contains(parent) && before.at(parent).is_array()) ||
          (after.contains(parent) && after.at(parent).is_array()))
        ptr = parent;
    }
    const std::string path = ptr.to_string();
    if (!shown.insert(path).second) continue;
    // A whole variant that one side lacks (an axis value added or removed; the "axes" line
    // says which) is named, not printed: it is a full definition.
    const bool whole_variant = ptr.parent_pointer().to_string() == "/variants";
    const auto text = [&](const nlohmann::json& j) {
      if (!j.contains(ptr)) return std::string("(absent)");
      return whole_variant ? std::string("{…}") : j.at(ptr).dump();
    };
    const std::string old_value = text(before), new_value = text(after);
    diffs.push_back(Cat(path.substr(1), ": ", old_value, " -> ", new_value));
  }
  return diffs;
}

}  // namespace rdfl
