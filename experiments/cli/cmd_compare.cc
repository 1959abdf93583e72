// rdfl compare: the main job. Trains MLE, DF, RDF and True on one domain and prints
// the paper's comparison table: θ, J(w_train) and J(avg) on each evaluation region.
#include <cmath>
#include <iostream>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/api/train_settings.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/interrupt.h"
#include "experiments/cli/regret_table.h"
#include "experiments/io/version.h"
#include "experiments/method/method_settings.h"
#include "experiments/method/regret_json.h"
#include "experiments/method/result_json.h"
#include "experiments/report/separating_digits.h"

namespace rdfl::cli {

namespace {

// Columns in terminal cells: UTF-8 continuation bytes (θ names such as "…") take none.
std::size_t DisplayWidth(const std::string& text) {
  std::size_t width = 0;
  for (unsigned char c : text) width += (c & 0xC0) != 0x80;
  return width;
}

std::string Joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

int RunCompare(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl compare: train MLE, DF, RDF and True and print the comparison table (the paper's Tables 1-3)");
  TrainFlags flags;
  std::string methods = "df,mle,rdf,true", out;
  std::vector<std::string> eval_pw;
  flags.Add(desc);
  desc.add_options()("methods", po::value(&methods)->default_value(methods),
                     "comma-separated subset of mle,df,rdf,true")(
      "eval-pw", po::value(&eval_pw)->composing(), "extra P(w) regions to report J(avg) on (repeatable)")(
      "out", po::value(&out), "write all results as JSON to this file (atomically)");
  po::variables_map vm;
  if (!Parse("compare", "--domain D [--pw SPEC] [--eval-pw SPEC ...] [--lambda 0,1,10]", desc, args, &vm))
    return 0;
  auto domain = flags.solver.MakeDecisionDomain();
  const DomainDefaults defaults = domain->defaults();
  std::vector<Method> method_list;
  for (const auto& m : Split(methods, ',')) method_list.push_back(ParseMethod(Trim(m), "--methods"));
  // --lambda is a list here: every λ is tried for RDF and the best deployed J(avg) on --pw kept.
  TrainFlags single = flags;
  single.lambda.clear();
  TrainSettings base = single.Resolve(*domain, Method::kRdf);  // each method: ForMethod below
  CheckFlagsApplyToMethods(base, method_list);
  std::vector<double> lambda_list{base.lambda};
  if (!flags.lambda.empty()) {
    lambda_list.clear();
    for (const auto& l : Split(flags.lambda, ',')) lambda_list.push_back(ParseLambda(Trim(l), "--lambda"));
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
    std::string method, theta, lambda;
    double J_train;
    std::vector<double> J_avg;
  };
  std::vector<Row> rows;
  // Ctrl-C / SIGTERM (experiments/cli/interrupt.h): the method training stops after its
  // step and keeps its best θ so far; the rows trained are kept, the methods and λ not
  // reached are left out and named. A second signal drops the run it lands in.
  const StopToken stop = InstallCooperativeStop("rdfl compare");
  std::vector<std::string> not_run;
  for (Method m : method_list) {
    if (stop.StopRequested()) {
      not_run.push_back(ToString(m));
      continue;
    }
    if (m == Method::kTrue && !domain->has_true_model()) {
      std::cerr << "compare: true: not applicable to " << flags.solver.domain
                << " (its truth is a nonlinear simulator, no model to plan with); row left out\n";
      continue;
    }
    std::vector<double> tried = m == Method::kRdf ? lambda_list : std::vector<double>{base.lambda};
    TrainResult best;
    TrainSettings best_settings;
    bool have = false;
    std::vector<double> lambdas_done;
    std::string interruption;
    for (double l : tried) {
      if (stop.StopRequested()) break;
      TrainSettings s = ForMethod(base, m);
      s.lambda = l;
      std::cerr << "compare: training " << ToString(m) << (m == Method::kRdf ? Cat(" (lambda ", l, ")") : "")
                << "\n";
      TrainResult r = Train(*domain, s, stop);
      if (!r.scored) break;
      lambdas_done.push_back(l);
      if (r.interrupted) interruption = Cat(ToString(m), " ", InterruptionSummary(s, r));
      if (const std::string warning = TrainingWarning(s, r); !warning.empty())
        std::cerr << "rdfl compare: " << warning << "\n";
      if (!have || r.test.J_avg > best.test.J_avg) {
        best = r;
        best_settings = s;
        have = true;
      }
    }
    if (!have) {
      not_run.push_back(ToString(m));
      continue;
    }
    if (!interruption.empty()) std::cerr << "rdfl compare: " << interruption << "\n";
    Row row{ToString(m),
            best.theta ? FormatTheta(*best.theta, *domain, 3) : "true dynamics",
            m == Method::kRdf ? Cat(best_settings.lambda) : "-",
            best.J_train,
            {}};
    nlohmann::json j =
        TrainResultJson(*domain, flags.solver.domain, flags.solver.domain_options, best_settings, best);
    nlohmann::json regions_json = nlohmann::json::array();
    for (const auto& region : regions) {
      const DeployedEvaluation e = EvaluateDeployed(
          *domain, best.theta, MakeQuadrature(region, &base.w_train), best_settings.evaluation);
      row.J_avg.push_back(e.J_avg);
      nlohmann::json rj = ToJson(e);
      rj["pw"] = region.spec;
      // Region 0 is the training P(w): its regret is the row's own (TrainResultJson).
      if (&region == &regions.front() && j.contains("regret"))
        rj["regret"] = j["regret"];
      else if (auto regret = RegretJson(*domain, best.theta, region, base.w_train, best_settings.evaluation))
        rj["regret"] = *regret;
      regions_json.push_back(rj);
    }
    j["regions"] = regions_json;
    if (m == Method::kRdf) j["lambdas_tried"] = lambdas_done;
    all.push_back(j);
    rows.push_back(row);
  }

  nlohmann::json result = {{"domain", flags.solver.domain}, {"results", all}};
  result["interrupted"] = stop.StopRequested();
  result["not_run"] = not_run;
  Stamp(result);
  RequireFinite(result, "compare");  // the table below prints the same numbers
  std::cout << flags.solver.domain << ": w_train = " << FormatPreference(base.w_train)
            << ", models trained on P(w) = " << base.pw.spec << " (" << ToString(base.pw.rule) << ", "
            << base.pw.points << " points), policy " << ToString(base.evaluation.policy) << "\n";
  // Columns as wide as their widest cell (θ strings grow with the parameter count).
  std::size_t theta_width = 6, lambda_width = 7;
  for (const auto& row : rows) {
    theta_width = std::max(theta_width, DisplayWidth(row.theta) + 2);
    lambda_width = std::max(lambda_width, row.lambda.size() + 2);
  }
  std::vector<std::size_t> region_width;
  for (const auto& region : regions)
    region_width.push_back(std::max<std::size_t>(12, region.spec.size() + 9));
  auto cell = [](const std::string& text, std::size_t width) {
    return text + std::string(width > DisplayWidth(text) ? width - DisplayWidth(text) : 1, ' ');
  };
  std::cout << cell("method", 7) << cell("theta", theta_width) << cell("lambda", lambda_width)
            << cell("J(w_train)", 12);
  for (std::size_t k = 0; k < regions.size(); ++k)
    std::cout << cell("J(avg) " + regions[k].spec, region_width[k]);
  std::cout << "\n";
  // Each return column with the decimals that tell its rows apart (at most 6 significant
  // digits): returns near 1 read the same at 2 decimals.
  std::vector<double> J_train_column;
  std::vector<std::vector<double>> J_avg_columns(regions.size());
  for (const auto& row : rows) {
    J_train_column.push_back(row.J_train);
    for (std::size_t k = 0; k < row.J_avg.size(); ++k) J_avg_columns[k].push_back(row.J_avg[k]);
  }
  const std::vector<std::string> J_train_text = FormatSeparating(J_train_column);
  std::vector<std::vector<std::string>> J_avg_text;
  for (const auto& column : J_avg_columns) J_avg_text.push_back(FormatSeparating(column));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& row = rows[r];
    std::cout << cell(row.method, 7) << cell(row.theta, theta_width) << cell(row.lambda, lambda_width)
              << cell(J_train_text[r], 12);
    for (std::size_t k = 0; k < row.J_avg.size(); ++k) std::cout << cell(J_avg_text[k][r], region_width[k]);
    std::cout << "\n";
  }
  PrintRegretTable(all, std::cout);
  if (!out.empty()) WriteFileAtomic(out, result.dump(2) + "\n");
  if (stop.StopRequested()) {
    std::cout.flush();
    std::vector<std::string> kept;
    for (const auto& row : rows) kept.push_back(row.method);
    std::cerr << "rdfl compare: interrupted by " << InterruptSignalName()
              << "; rows kept: " << (kept.empty() ? std::string("none") : Joined(kept))
              << "; not run: " << (not_run.empty() ? std::string("none") : Joined(not_run))
              << (out.empty() ? "" : Cat("; written to ", out)) << "\n";
    return InterruptExitCode();
  }
  return 0;
}

}  // namespace rdfl::cli
