#include "experiments/reproduce/table_settings.h"

#include "core/error.h"
#include "core/registry.h"
#include "experiments/method/decision_domain.h"
#include "experiments/reproduce/lqr_rows.h"

namespace rdfl {

SweepDefinition Definition(const std::string& domain_name, std::vector<Method> methods,
                           std::vector<double> lambdas, const std::string& w_train,
                           std::vector<std::string> pws, std::vector<std::string> eval_pws, int seeds,
                           int points, std::vector<std::string> domain_options) {
  DomainConfig config;  // the defaults below are those of the domain with these options
  for (const auto& kv : domain_options) config.Set(kv);
  auto domain = CreateDecisionDomain(domain_name, config);  // either planner family
  SweepDefinition d;
  d.domain = domain_name;
  d.domain_options = std::move(domain_options);
  d.base = DefaultSettings(*domain, Method::kDf);
  d.base.w_train = ParsePreference(w_train, domain->num_bases(), "w_train");
  d.methods = std::move(methods);
  d.lambdas = std::move(lambdas);
  d.w_trains = {d.base.w_train};
  for (const auto& spec : pws) {
    PwOptions o = d.base.pw;
    o.spec = spec;
    if (points > 0) o.points = points;
    d.pws.push_back(o);
  }
  for (const auto& spec : eval_pws) {
    PwOptions o = d.base.pw;
    o.spec = spec;
    d.eval_pws.push_back(o);
  }
  d.seeds = seeds;
  d.root_seed = 2023;
  return d;
}

Experiment SecondSeedSet(const Experiment& first) {
  Experiment second = first;
  second.definition.first_seed = first.definition.first_seed + first.definition.seeds;
  second.name = Cat(first.name, "-seeds-", second.definition.first_seed, "-",
                    second.definition.first_seed + second.definition.seeds - 1);
  return second;
}

std::vector<TableSetting> PaperTableSettings(int seeds) {
  const std::vector<Method> all{Method::kDf, Method::kMle, Method::kRdf, Method::kTrue};
  const std::vector<Method> learned{Method::kDf, Method::kMle, Method::kRdf};
  const auto registered = [](const std::string& d) { return DomainRegistry::Global().Contains(d); };
  std::vector<TableSetting> out;
  TableSetting toy;
  toy.target = "table2";
  toy.section = "## Table 2: synthetic toy";
  toy.id = toy.table = "table2";
  toy.title = "Toy, w_train = 1 (RDF trained on [0.5, 1], λ from {0, 1, 10})";
  toy.figure = "fig4_returns_vs_w_toy";
  toy.domain = "toy (w_train 1)";
  toy.model_class = "step size c (1 parameter)";
  toy.experiment = {"table2-toy",
                    Definition("toy", all, {0, 1, 10}, "1", {"uniform:0.5:1"}, {"uniform:0.75:1"}, seeds)};
  out.push_back(toy);
  for (const auto& [w, pw] : std::vector<std::pair<std::string, std::string>>{{"0.25", "uniform:0:0.5"},
                                                                              {"0.75", "uniform:0.5:1"}}) {
    TableSetting s;
    s.target = s.table = "table1";
    s.section = "## Table 1: cancer";
    s.id = "table1_" + w;
    s.title = "Cancer, w_train = " + w;
    s.figure = "fig4_returns_vs_w_cancer_" + w;
    s.domain = "cancer (w_train " + w + ")";
    s.model_class = "linear MTD model on the grid";
    s.experiment = {"table1-cancer-" + w, Definition("cancer", all, {1}, w, {pw}, {}, seeds)};
    s.second_seed_set = true;
    s.replication = Replication::kPatients;
    out.push_back(s);
  }
  for (const LqrTableSetting& l : LqrTable1Settings()) {  // the soft-LQR rows (lqr_rows.h)
    if (!registered(l.domain)) continue;
    TableSetting s;
    s.target = s.table = "table1";
    s.section = "## Table 1: cancer";
    s.id = "table1_" + l.domain + "_" + l.w_train;
    s.title = "Cancer planned by soft LQR (" + l.domain + "), w_train = " + l.w_train;
    s.figure = "fig4_returns_vs_w_" + l.domain + "_" + l.w_train;
    s.domain = l.domain + " (w_train " + l.w_train + ")";
    s.model_class = "linear compartments, soft LQR";
    s.experiment = {"table1-" + l.domain + "-" + l.w_train,
                    Definition(l.domain, l.methods, {1}, l.w_train, {l.pw}, {}, seeds)};
    s.second_seed_set = true;
    s.replication = l.replication;
    out.push_back(s);
  }
  if (registered("mountain-car")) {
    TableSetting s;
    s.target = s.id = s.table = "table3";
    s.section = "## Table 3: mountain car";
    s.title = "Mountain car, w_train = 0.95";
    s.figure = "fig4_returns_vs_w_mountain_car";
    s.domain = "mountain car (w_train 0.95)";
    s.model_class = "15 × 15 tabular, 5859 logits";
    s.experiment = {"table3-mountain-car",
                    Definition("mountain-car", all, {1}, "0.95", {"uniform:0.75:1"}, {}, seeds)};
    out.push_back(s);
  }
  if (registered("point-mass")) {
    // The nonlinear continuous-control domain planned by soft LQR (docs/domains/point-mass.md).
    // True is left out: the truth is a simulator, with no linear model to plan with.
    TableSetting s;
    s.target = s.id = s.table = "table4";
    s.section = "## Table 4: point mass, planned by soft LQR";
    s.title = "Point mass, w_train = 0.75 (towards target A)";
    s.figure = "fig4_returns_vs_w_point_mass";
    s.domain = "point mass (w_train 0.75)";
    s.model_class = "linear drag, 3 parameters, soft LQR";
    s.experiment = {"table4-point-mass",
                    Definition("point-mass", learned, {1}, "0.75", {"uniform:0:1"}, {}, seeds)};
    out.push_back(s);
  }
  if (registered("mountain-car")) {
    // Model classes that cannot represent the physics (docs/domains/mountain-car.md,
    // "Misspecified model classes"), each with the domain's defaults for that class.
    struct ModelClassRun {
      std::string id, title, model_class;
      std::vector<std::string> options;
    };
    for (const auto& c : std::vector<ModelClassRun>{
             {"physics",
              "linearised physics, 3 parameters (model=physics)",
              "linearised physics, 3 parameters",
              {"model=physics"}},
             {"coarse",
              "7 × 7 tabular, 1215 logits (model_nodes=7)",
              "7 × 7 tabular, 1215 logits",
              {"model_nodes=7"}},
             {"tied", "15 × 15, 9 tied logits (model=tied)", "15 × 15, 9 tied logits", {"model=tied"}}}) {
      TableSetting s;
      s.target = "table3-classes";
      s.section = "## Table 3 with misspecified model classes: mountain car";
      s.id = "table3_" + c.id;
      s.table = "table3-" + c.id;
      s.title = "Mountain car, w_train = 0.95, " + c.title;
      s.figure = "fig4_returns_vs_w_mountain_car_" + c.id;
      s.domain = "mountain car (w_train 0.95)";
      s.model_class = c.model_class;
      s.experiment = {"table3-mc-" + c.id, Definition("mountain-car", all, {1}, "0.95", {"uniform:0.75:1"},
                                                      {}, seeds, 0, c.options)};
      s.room_above_df = true;
      out.push_back(s);
    }
  }
  for (auto& s : BenchmarkMapSettings(seeds)) out.push_back(std::move(s));
  return out;
}

std::vector<TableSetting> BenchmarkMapSettings(int seeds) {
  struct Benchmark {
    std::string domain, model_class;
    std::vector<std::string> options;
  };
  // Model classes: docs/domains/<name>.md. fruit-tree at its default depth 6.
  const std::vector<Benchmark> benchmarks = {
      {"deep-sea-treasure", "slip per direction, 4 parameters", {}},
      {"resource-gathering", "slip per direction, 4 parameters", {}},
      {"fruit-tree", "slip per action, 2 parameters", {}},
      {"four-room", "slip per direction, no wind, 4 parameters", {}},
  };
  std::vector<TableSetting> out;
  for (const Benchmark& b : benchmarks) {
    if (!DomainRegistry::Global().Contains(b.domain)) continue;
    DomainConfig config;
    for (const auto& kv : b.options) config.Set(kv);
    const DomainDefaults defaults = CreateDecisionDomain(b.domain, config)->defaults();
    TableSetting s;
    s.target = "map";
    s.section = "## Benchmark domains";
    s.id = s.table = "bench_" + b.domain;
    s.title = Cat(b.domain, ", w_train = ", defaults.w_train);
    s.figure = "";
    s.domain = Cat(b.domain, " (w_train ", defaults.w_train, ")");
    s.model_class = b.model_class;
    s.experiment = {"map-" + b.domain,
                    Definition(b.domain, {Method::kDf, Method::kMle, Method::kRdf, Method::kTrue},
                               {defaults.lambda}, defaults.w_train, {defaults.pw}, {}, seeds, 0, b.options)};
    s.replication = Replication::kProblemInstances;
    s.map_only = true;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace rdfl
