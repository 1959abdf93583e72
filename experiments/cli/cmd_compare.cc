// rdfl compare: the main job. Trains MLE, DF, RDF and True on one domain and prints
// the paper's comparison table: θ, J(w_train) and J(avg) on each evaluation region.
#include <iomanip>
#include <iostream>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/cli/common.h"
#include "experiments/cli/train_settings.h"
#include "experiments/json_io.h"

namespace rdfl::cli {

int RunCompare(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl compare: train MLE, DF, RDF and True and print the comparison table (the paper's Tables 1-3)");
  TrainFlags flags;
  std::string methods = "df,mle,rdf,true", lambdas, out;
  std::vector<std::string> eval_pw;
  flags.Add(desc);
  desc.add_options()("methods", po::value(&methods)->default_value(methods),
                     "comma-separated subset of mle,df,rdf,true")(
      "lambdas", po::value(&lambdas),
      "λ values in [0, 1000000] tried for RDF; the one with the best deployed J(avg) on --pw is kept "
      "(default: --lambda)")("eval-pw", po::value(&eval_pw)->composing(),
                             "extra P(w) regions to report J(avg) on (repeatable)")(
      "out", po::value(&out), "write all results as JSON to this file (atomically)");
  po::variables_map vm;
  if (!Parse("compare", "--domain D [--pw SPEC] [--eval-pw SPEC ...] [--lambdas 0,1,10]", desc, args, &vm)) return 0;
  auto domain = flags.solver.MakeDomain();
  const DomainDefaults defaults = domain->defaults();
  std::vector<Method> method_list;
  for (const auto& m : Split(methods, ',')) method_list.push_back(ParseMethod(Trim(m)));
  const TrainSettings base = flags.Resolve(*domain, Method::kDf);
  std::vector<double> lambda_list{base.lambda};
  if (!lambdas.empty()) {
    lambda_list.clear();
    for (const auto& l : Split(lambdas, ',')) lambda_list.push_back(ParseLambda(l, "--lambdas"));
  }
  std::vector<PwOptions> regions{base.pw};
  for (const auto& spec : eval_pw) {
    PwOptions o = base.pw;
    o.spec = spec;
    MakeQuadrature(o, &base.w_train);
    regions.push_back(o);
  }

  nlohmann::json all = nlohmann::json::array();
  struct Row {
    std::string method, theta;
    double J_train;
    std::vector<double> J_avg;
  };
  std::vector<Row> rows;
  for (Method m : method_list) {
    std::vector<double> tried = m == Method::kRdf ? lambda_list : std::vector<double>{base.lambda};
    TrainResult best;
    TrainSettings best_settings;
    bool have = false;
    for (double l : tried) {
      TrainSettings s = base;
      s.method = m;
      s.lambda = l;
      std::cerr << "compare: training " << ToString(m) << (m == Method::kRdf ? Cat(" (lambda ", l, ")") : "") << "\n";
      TrainResult r = Train(*domain, s);
      if (!have || r.test.J_avg > best.test.J_avg) {
        best = r;
        best_settings = s;
        have = true;
      }
    }
    Row row{ToString(m), best.theta ? FormatTheta(*best.theta, domain->model(), 3) : "true dynamics", best.J_train, {}};
    nlohmann::json j = TrainResultJson(*domain, flags.solver.domain, flags.solver.domain_options, best_settings, best);
    nlohmann::json regions_json = nlohmann::json::array();
    for (const auto& region : regions) {
      const DeployedEvaluation e = EvaluateDeployed(*domain, best.theta, MakeQuadrature(region, &base.w_train), best_settings.evaluation);
      row.J_avg.push_back(e.J_avg);
      nlohmann::json rj = ToJson(e);
      rj["pw"] = region.spec;
      regions_json.push_back(rj);
    }
    j["regions"] = regions_json;
    if (m == Method::kRdf) j["lambdas_tried"] = lambda_list;
    all.push_back(j);
    rows.push_back(row);
  }

  const nlohmann::json result = {{"domain", flags.solver.domain}, {"results", all}};
  RequireFinite(result, "compare");  // the table below prints the same numbers
  std::cout << flags.solver.domain << ": w_train = " << FormatPreference(base.w_train) << ", models trained on P(w) = "
            << base.pw.spec << " (" << ToString(base.pw.rule) << ", " << base.pw.points << " points), policy "
            << ToString(base.evaluation.policy) << "\n";
  std::cout << std::left << std::setw(7) << "method" << std::setw(28) << "theta" << std::setw(12) << "J(w_train)";
  for (const auto& region : regions) std::cout << std::setw(24) << ("J(avg) " + region.spec);
  std::cout << "\n" << std::fixed << std::setprecision(2);
  for (const auto& row : rows) {
    std::cout << std::setw(7) << row.method << std::setw(28) << row.theta << std::setw(12) << row.J_train;
    for (double v : row.J_avg) std::cout << std::setw(24) << v;
    std::cout << "\n";
  }
  if (!out.empty()) WriteFileAtomic(out, result.dump(2) + "\n");
  return 0;
}

}  // namespace rdfl::cli
