#include "experiments/sweep/definition_cells.h"

#include <cmath>
#include <set>

#include "core/error.h"
#include "core/parse.h"
#include "core/pw_spec.h"
#include "core/regular_file.h"
#include "core/rng.h"
#include "experiments/method/objective_terms.h"
#include "experiments/sweep/cell_key.h"
#include "experiments/sweep/sweep_definition.h"

namespace rdfl {

namespace {

std::string Shown(const nlohmann::json& v) {
  const std::string s = v.dump();
  return s.size() <= 60 ? s : s.substr(0, 57) + "...";
}

bool IsFinite(const nlohmann::json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

// Checks of one definition (a sweep without axes, or one variant), naming its fields as
// "definition.F" (or "definition.variants.LABEL.F").
struct DefinitionReader {
  const nlohmann::json& d;
  std::string where, prefix;

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(Cat(where, ": field '", prefix, field, "' ", what));
  }
  const nlohmann::json& Need(const std::string& field) const {
    if (!d.contains(field)) Fail(field, "is missing (not a manifest of an rdfl sweep, or an edited file)");
    return d.at(field);
  }
  const nlohmann::json& NeedArray(const std::string& field, bool non_empty) const {
    const auto& v = Need(field);
    if (!v.is_array() || (non_empty && v.empty()))
      Fail(field, Cat("must be a", non_empty ? " non-empty" : "n", " list (got ", Shown(v), ")"));
    return v;
  }
  long long Integer(const std::string& field, const nlohmann::json& v, long long lo, long long hi) const {
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
      Fail(field, Cat("must be an integer in [", lo, ", ", hi, "] (got ", Shown(v), ")"));
    return v.get<long long>();
  }

  // A preference as PreferenceJson writes it: a number in [0, 1] for K = 2, else K >= 3
  // finite non-negative numbers summing to 1. Returns K.
  int Preference(const std::string& field, const nlohmann::json& w) const {
    if (w.is_number()) {
      if (!IsFinite(w) || w.get<double>() < 0.0 || w.get<double>() > 1.0)
        Fail(field,
             Cat("must be a preference: a number in [0, 1] or a list summing to 1 (got ", Shown(w), ")"));
      return 2;
    }
    double sum = 0.0;
    bool ok = w.is_array() && w.size() >= 3;
    for (const auto& x : ok ? w : nlohmann::json::array()) {
      ok = ok && IsFinite(x) && x.get<double>() >= 0.0;
      if (ok) sum += x.get<double>();
    }
    if (!ok || std::abs(sum - 1.0) > 1e-9)
      Fail(field,
           Cat("must be a preference: a number in [0, 1] or a list of K >= 3 numbers >= 0 summing to 1 "
               "(got ",
               Shown(w), ")"));
    return static_cast<int>(w.size());
  }

  PwOptions Pw(const std::string& field, const nlohmann::json& p, int bases) const {
    if (!p.is_object() || !p.contains("spec") || !p.at("spec").is_string() || !p.contains("points") ||
        !p.contains("rule") || !p.at("rule").is_string())
      Fail(field, Cat("must be {\"spec\": P(w) spec, \"points\": N, \"rule\": rule} (got ", Shown(p), ")"));
    PwOptions o;
    o.spec = p.at("spec").get<std::string>();
    o.points = static_cast<int>(Integer(field + ".points", p.at("points"), 1, 100000));
    o.bases = bases;
    try {
      o.rule = ParseQuadratureRule(p.at("rule").get<std::string>());
    } catch (const InputError& e) {
      Fail(field + ".rule", Cat("is not a quadrature rule: ", e.what()));
    }
    return o;
  }
};

Preference ToPreference(const nlohmann::json& w) {
  if (w.is_number()) return Eigen::Vector2d(w.get<double>(), 1.0 - w.get<double>());
  Preference v(static_cast<Eigen::Index>(w.size()));
  for (std::size_t k = 0; k < w.size(); ++k) v[static_cast<Eigen::Index>(k)] = w[k].get<double>();
  return v;
}

// Appends the cells of one definition without axes, keyed exactly as EnumerateCells keys
// them (sweep_definition.cc, AppendCells): the resolved settings rebuilt from the JSON.
void AppendCells(const nlohmann::json& d, const std::string& where, const std::string& prefix,
                 const nlohmann::json& axis_values, std::map<std::string, DefinitionCell>* out) {
  const DefinitionReader r{d, where, prefix};
  if (!d.is_object())
    throw InputError(Cat(where, ": field '", prefix, "' must be an object (got ", Shown(d), ")"));
  const auto& domain = r.Need("domain");
  if (!domain.is_string()) r.Fail("domain", Cat("must be a domain name (got ", Shown(domain), ")"));
  const auto& options = r.NeedArray("domain_options", false);
  for (const auto& o : options)
    if (!o.is_string())
      r.Fail("domain_options", Cat("must be a list of KEY=VALUE strings (got ", Shown(o), ")"));
  std::vector<std::string> methods;
  for (const auto& m : r.NeedArray("methods", true)) {
    if (!m.is_string() || (m != "mle" && m != "df" && m != "rdf" && m != "true"))
      r.Fail("methods", Cat("must list methods of mle, df, rdf, true (got ", Shown(m), ")"));
    for (const auto& seen : methods)
      if (seen == m.get<std::string>()) r.Fail("methods", Cat("names ", Shown(m), " twice"));
    methods.push_back(m.get<std::string>());
  }
  const auto& lambdas = r.NeedArray("lambdas", false);
  std::set<double> distinct_lambdas;
  for (const auto& l : lambdas) {
    if (!IsFinite(l) || l.get<double>() < 0.0 || l.get<double>() > kMaxLambda)
      r.Fail("lambdas", Cat("must list numbers in [0, ", kMaxLambda, "] (got ", Shown(l), ")"));
    if (!distinct_lambdas.insert(l.get<double>()).second)
      r.Fail("lambdas", Cat("names ", Shown(l), " twice"));
  }
  for (const auto& m : methods)
    if (m == "rdf" && lambdas.empty()) r.Fail("lambdas", "must not be empty when methods has rdf");
  const auto& w_trains = r.NeedArray("w_trains", true);
  int bases = 0;
  for (std::size_t i = 0; i < w_trains.size(); ++i) {
    const int k = r.Preference(Cat("w_trains[", i, "]"), w_trains[i]);
    if (bases && k != bases)
      r.Fail(Cat("w_trains[", i, "]"), Cat("has K = ", k, " bases, w_trains[0] ", bases));
    bases = k;
    for (std::size_t j = 0; j < i; ++j)
      if (w_trains[j] == w_trains[i]) r.Fail("w_trains", Cat("names ", Shown(w_trains[i]), " twice"));
  }
  std::vector<PwOptions> pws;
  const auto& pw_json = r.NeedArray("pws", true);
  for (std::size_t i = 0; i < pw_json.size(); ++i)
    pws.push_back(r.Pw(Cat("pws[", i, "]"), pw_json[i], bases));
  std::vector<std::string> eval_specs;
  if (d.contains("eval_pws")) {
    const auto& e = r.NeedArray("eval_pws", true);
    for (std::size_t i = 0; i < e.size(); ++i)
      eval_specs.push_back(r.Pw(Cat("eval_pws[", i, "]"), e[i], bases).spec);
  }
  const long long seeds = r.Integer("seeds", r.Need("seeds"), 1, kMaxSweepCells);
  const long long first_seed =
      d.contains("first_seed") ? r.Integer("first_seed", d.at("first_seed"), 0, 1LL << 40) : 0;
  const auto& root = r.Need("root_seed");
  if (!root.is_number_unsigned() && !(root.is_number_integer() && root.get<long long>() >= 0))
    r.Fail("root_seed", Cat("must be an integer >= 0 (got ", Shown(root), ")"));
  const std::uint64_t root_seed = root.get<std::uint64_t>();
  const auto& shared = r.Need("shared");
  if (!shared.is_object()) r.Fail("shared", Cat("must be an object of settings (got ", Shown(shared), ")"));
  long long per_seed = 0;
  for (const auto& m : methods) per_seed += m == "rdf" ? static_cast<long long>(lambdas.size()) : 1;
  const long long cells = per_seed * static_cast<long long>(w_trains.size() * pws.size()) * seeds;
  if (cells + static_cast<long long>(out->size()) > kMaxSweepCells)
    r.Fail("seeds", Cat("makes ", cells, " cells, more than the ", kMaxSweepCells, " a sweep may have"));
  // The test preferences of each (w_train, P(w)): what every row's per_w lists.
  std::vector<std::vector<std::vector<std::vector<double>>>> tests(w_trains.size());
  for (std::size_t wi = 0; wi < w_trains.size(); ++wi) {
    const Preference w = ToPreference(w_trains[wi]);
    for (std::size_t pi = 0; pi < pws.size(); ++pi) {
      Quadrature q;
      try {
        q = MakeQuadrature(pws[pi], &w);
      } catch (const std::exception& e) {
        r.Fail(Cat("pws[", pi, "]"), Cat("is not a P(w) this rdfl can integrate: ", e.what()));
      }
      std::vector<std::vector<double>> points;
      for (const auto& p : q.points) points.emplace_back(p.data(), p.data() + p.size());
      tests[wi].push_back(std::move(points));
    }
  }
  for (const auto& m : methods)
    for (std::size_t wi = 0; wi < w_trains.size(); ++wi)
      for (std::size_t pi = 0; pi < pws.size(); ++pi) {
        const std::vector<nlohmann::json> ls =
            m == "rdf" ? std::vector<nlohmann::json>(lambdas.begin(), lambdas.end())
                       : std::vector<nlohmann::json>{nlohmann::json(0.0)};
        for (const auto& lambda : ls)
          for (long long s = first_seed; s < first_seed + seeds; ++s) {
            DefinitionCell c;
            c.method = m;
            c.lambda = m == "rdf" ? nlohmann::json(lambda.get<double>()) : nlohmann::json(nullptr);
            c.w_train = w_trains[wi];
            c.pw_spec = pws[pi].spec;
            c.pw_points = pws[pi].points;
            c.pw_rule = ToString(pws[pi].rule);
            c.seed_index = static_cast<int>(s);
            c.seed = DeriveSeed(root_seed, static_cast<std::uint64_t>(s));
            c.axes = axis_values;
            c.bases = bases;
            c.test_points = tests[wi][pi];
            c.eval_pw_specs = eval_specs;
            nlohmann::json resolved = {{"domain", domain},  {"domain_options", options},
                                       {"method", m},       {"lambda", lambda.get<double>()},
                                       {"pw", pw_json[pi]}, {"w_train", w_trains[wi]},
                                       {"seed", c.seed},    {"shared", shared}};
            if (d.contains("eval_pws")) resolved["eval_pws"] = d.at("eval_pws");
            if (d.contains("inputs") && !d.at("inputs").is_null() && !d.at("inputs").empty())
              resolved["inputs"] = d.at("inputs");
            if (axis_values.is_object()) resolved["axes"] = axis_values;
            const std::string key = HashKey(resolved.dump());
            if (!out->emplace(key, std::move(c)).second)
              throw InputError(Cat(where, ": two cells of the definition have the same key ", key,
                                   " (an edited manifest)"));
          }
      }
}

}  // namespace

std::map<std::string, DefinitionCell> DefinitionCells(const nlohmann::json& definition,
                                                      const std::string& where) {
  std::map<std::string, DefinitionCell> cells;
  if (!definition.is_object())
    throw InputError(Cat(where, ": field 'definition' must be an object (got ", Shown(definition), ")"));
  if (!definition.contains("variants")) {
    AppendCells(definition, where, "definition.", nullptr, &cells);
    return cells;
  }
  // With axes: one variant per combination of axis values, the last axis fastest, each
  // keyed by its label ("name=value,…" over the values in name order, VariantLabel).
  const DefinitionReader r{definition, where, "definition."};
  const auto& axes = r.NeedArray("axes", true);
  const auto& variants = r.Need("variants");
  if (!variants.is_object()) r.Fail("variants", Cat("must be an object (got ", Shown(variants), ")"));
  long long combinations = 1;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const auto& axis = axes[a];
    bool ok = axis.is_object() && axis.contains("name") && axis.at("name").is_string() &&
              axis.contains("values") && axis.at("values").is_array() && !axis.at("values").empty();
    for (const auto& v : ok ? axis.at("values") : nlohmann::json::array()) ok = ok && v.is_string();
    if (!ok)
      r.Fail(Cat("axes[", a, "]"),
             Cat("must be {\"name\": …, \"values\": [text, …]} (got ", Shown(axis), ")"));
    combinations *= static_cast<long long>(axis.at("values").size());
    if (combinations > kMaxAxisCombinations)
      r.Fail("axes", Cat("make more than ", kMaxAxisCombinations, " combinations"));
  }
  if (static_cast<long long>(variants.size()) != combinations)
    r.Fail("variants", Cat("has ", variants.size(), " variants; the axes make ", combinations));
  std::vector<std::size_t> at(axes.size(), 0);
  for (bool more = true; more;) {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t a = 0; a < axes.size(); ++a)
      values[axes[a].at("name").get<std::string>()] = axes[a].at("values")[at[a]];
    std::string label;
    for (const auto& [name, value] : values.items())
      label += (label.empty() ? "" : ",") + name + "=" + value.get<std::string>();
    if (!variants.contains(label)) r.Fail("variants", Cat("has no variant '", label, "' of the axes"));
    AppendCells(variants.at(label), where, Cat("definition.variants.", label, "."), values, &cells);
    more = false;
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++at[a] < axes[a].at("values").size()) {
        more = true;
        break;
      }
      at[a] = 0;
    }
  }
  return cells;
}

namespace {

[[noreturn]] void RowFail(const std::string& where, const std::string& field, const std::string& what) {
  throw InputError(Cat(where, ": field '", field, "' ", what));
}

void NeedFinite(const nlohmann::json& v, const std::string& where, const std::string& field) {
  if (!IsFinite(v)) RowFail(where, field, Cat("must be a finite number (got ", Shown(v), ")"));
}

// A preference or per-basis vector of K entries (a number stands for K = 2 preferences).
void NeedVector(const nlohmann::json& v, int bases, bool number_means_two, const std::string& where,
                const std::string& field) {
  const bool ok_number = number_means_two && bases == 2 && v.is_number();
  const bool ok_array = v.is_array() && static_cast<int>(v.size()) == bases;
  if (!ok_number && !ok_array)
    RowFail(where, field,
            Cat("must have K = ", bases, " entries, as the sweep's bases (got ", Shown(v), ")"));
  for (const auto& x : ok_number ? nlohmann::json::array({v}) : v) NeedFinite(x, where, field);
}

}  // namespace

void CheckRowAgainstCells(const nlohmann::json& row, const std::map<std::string, DefinitionCell>& cells,
                          const std::string& where) {
  const std::string key = row.at("key").get<std::string>();
  const auto found = cells.find(key);
  if (found == cells.end())
    throw InputError(
        Cat(where, ": cell ", key,
            " is not a cell of the sweep's definition (manifest.json): a row of another sweep, or "
            "an edited file; remove the line"));
  const DefinitionCell& c = found->second;
  const auto same = [&](const char* field, const nlohmann::json& expected) {
    const nlohmann::json got = row.value(field, nlohmann::json());
    if (got != expected)
      RowFail(where, field,
              Cat("is ", Shown(got), " but cell ", key, " of the definition has ", Shown(expected)));
  };
  same("method", c.method);
  if (c.method == "rdf") same("lambda", c.lambda);
  same("w_train", c.w_train);
  same("pw", c.pw_spec);
  if (row.contains("pw_points")) same("pw_points", c.pw_points);
  if (row.contains("pw_rule")) same("pw_rule", c.pw_rule);
  same("seed_index", c.seed_index);
  if (c.axes.is_object()) same("axes", c.axes);
  for (const char* f : {"J_train", "J_avg"}) NeedFinite(row.at(f), where, f);
  if (row.contains("EUM")) NeedFinite(row.at("EUM"), where, "EUM");
  for (const char* f : {"history", "restart_objectives"})
    if (row.contains(f))
      for (const auto& x : row.at(f)) NeedFinite(x, where, f);
  const auto& per_w = row.at("per_w");
  if (per_w.size() != c.test_points.size())
    RowFail(where, "per_w",
            Cat("has ", per_w.size(), " test preferences; the cell's P(w) '", c.pw_spec, "' (", c.pw_points,
                " points, ", c.pw_rule, ") has ", c.test_points.size()));
  for (std::size_t i = 0; i < per_w.size(); ++i) {
    const std::string at = Cat("per_w[", i, "]");
    const auto& p = per_w[i];
    NeedVector(p.at("w"), c.bases, true, where, at + ".w");
    const Preference w = ToPreference(p.at("w"));
    for (int k = 0; k < c.bases; ++k)
      if (std::abs(w[k] - c.test_points[i][static_cast<std::size_t>(k)]) > 1e-9)
        RowFail(where, at + ".w",
                Cat("is ", Shown(p.at("w")), " but the cell's test preference ", i,
                    " is not (its weight of basis ", k, " is ",
                    RoundTripText(c.test_points[i][static_cast<std::size_t>(k)]), ")"));
    NeedFinite(p.at("J"), where, at + ".J");
    if (p.contains("V")) NeedVector(p.at("V"), c.bases, false, where, at + ".V");
  }
  const nlohmann::json regions = row.value("regions", nlohmann::json());
  if (c.eval_pw_specs.empty()) {
    if (!regions.is_null())
      RowFail(where, "regions", "is in a row of a sweep without --eval-pw regions; remove it");
    return;
  }
  if (!regions.is_array() || regions.size() != c.eval_pw_specs.size())
    RowFail(where, "regions",
            Cat("must list the ", c.eval_pw_specs.size(), " --eval-pw regions of the definition"));
  for (std::size_t k = 0; k < regions.size(); ++k) {
    const std::string at = Cat("regions[", k, "]");
    if (!regions[k].is_object() || regions[k].value("pw", nlohmann::json()) != c.eval_pw_specs[k])
      RowFail(where, at + ".pw", Cat("must be '", c.eval_pw_specs[k], "'"));
    NeedFinite(regions[k].value("J_avg", nlohmann::json()), where, at + ".J_avg");
  }
}

nlohmann::json ReadManifestDefinition(const std::string& dir, bool required) {
  const std::string path = dir + "/manifest.json";
  if (FileKind(path) == "missing") {
    if (!required) return nullptr;
    throw InputError(Cat("'", dir, "' holds no sweep (no manifest.json)"));
  }
  const nlohmann::json manifest =
      nlohmann::json::parse(ReadRegularFile(path, path, 64 << 20), nullptr, false);
  if (manifest.is_discarded())
    throw InputError(Cat(path, ": not valid JSON; the file was edited or corrupted"));
  if (!manifest.is_object() || !manifest.contains("definition") || !manifest.at("definition").is_object())
    throw InputError(Cat(path, ": not a valid manifest (no readable sweep definition)"));
  return manifest.at("definition");
}

}  // namespace rdfl
