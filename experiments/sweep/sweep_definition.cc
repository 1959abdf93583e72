#include "experiments/sweep/sweep_definition.h"

#include <cstdio>

#include "core/error.h"
#include "core/rng.h"
#include "experiments/json_io.h"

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

nlohmann::json PwJson(const PwOptions& pw) {
  return {{"spec", pw.spec}, {"points", pw.points}, {"rule", ToString(pw.rule)}};
}

}  // namespace

std::string HashKey(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json SweepDefinition::ToJson() const {
  nlohmann::json j;
  j["domain"] = domain;
  j["domain_options"] = domain_options;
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
  j["root_seed"] = root_seed;
  j["shared"] = SharedSettingsJson(base);
  return j;
}

void SweepDefinition::Validate() const {
  if (methods.empty()) throw InputError("--methods: give at least one of mle, df, rdf, true");
  if (pws.empty()) throw InputError("--pw: give at least one P(w) spec");
  if (w_trains.empty()) throw InputError("--w-train: give at least one training preference");
  if (seeds < 1) throw InputError(Cat("--seeds: must be >= 1 (got ", seeds, ")"));
  bool rdf = false;
  for (Method m : methods) rdf = rdf || m == Method::kRdf;
  if (rdf && lambdas.empty()) throw InputError("--lambda: RDF cells need at least one λ");
  for (double l : lambdas)
    if (!(l >= 0.0)) throw InputError(Cat("--lambda: every λ must be >= 0 (got ", l, ")"));
}

std::vector<SweepCell> EnumerateCells(const SweepDefinition& d) {
  d.Validate();
  std::vector<SweepCell> cells;
  const nlohmann::json shared = SharedSettingsJson(d.base);
  for (Method m : d.methods)
    for (std::size_t wi = 0; wi < d.w_trains.size(); ++wi)
      for (std::size_t pi = 0; pi < d.pws.size(); ++pi) {
        const std::vector<double> lambdas = m == Method::kRdf ? d.lambdas : std::vector<double>{0.0};
        for (double lambda : lambdas)
          for (int s = 0; s < d.seeds; ++s) {
            SweepCell c;
            c.index = static_cast<int>(cells.size());
            c.method = m;
            c.lambda = lambda;
            c.pw_index = static_cast<int>(pi);
            c.w_train_index = static_cast<int>(wi);
            c.seed_index = s;
            c.seed = DeriveSeed(d.root_seed, static_cast<std::uint64_t>(s));
            c.settings = d.base;
            c.settings.method = m;
            c.settings.lambda = lambda;
            c.settings.pw = d.pws[pi];
            c.settings.w_train = d.w_trains[wi];
            c.settings.seed = c.seed;
            c.resolved = {{"domain", d.domain},
                          {"domain_options", d.domain_options},
                          {"method", ToString(m)},
                          {"lambda", lambda},
                          {"pw", PwJson(d.pws[pi])},
                          {"w_train", PreferenceJson(d.w_trains[wi])},
                          {"seed", c.seed},
                          {"shared", shared}};
            if (!d.eval_pws.empty()) c.resolved["eval_pws"] = d.ToJson()["eval_pws"];
            c.key = HashKey(c.resolved.dump());
            cells.push_back(std::move(c));
          }
      }
  return cells;
}

std::vector<std::string> DefinitionDifferences(const nlohmann::json& before, const nlohmann::json& after) {
  std::vector<std::string> diffs;
  const nlohmann::json patch = nlohmann::json::diff(before, after);
  for (const auto& op : patch) {
    const std::string path = op["path"].get<std::string>();
    const nlohmann::json::json_pointer ptr(path);
    const std::string old_value = before.contains(ptr) ? before.at(ptr).dump() : "(absent)";
    const std::string new_value = after.contains(ptr) ? after.at(ptr).dump() : "(absent)";
    diffs.push_back(Cat(path.substr(1), ": ", old_value, " -> ", new_value));
  }
  return diffs;
}

}  // namespace rdfl
