// rdfl export: the flags; the files are written by ExportProblem (experiments/api/export_problem.cc).
#include <iostream>

#include "experiments/cli/commands.h"

namespace rdfl::cli {

int RunExport(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl export: the problem at θ (P_θ, ∂P_θ/∂θ, P*, rewards, d0, lift) as Matrix Market files and "
      "problem.json "
      "with the RDF objective and its gradient");
  ExportSettings s;
  std::string theta;
  s.solver.Add(desc);
  s.pw.Add(desc, "P(w) of the RDF objective (default: the domain's)");
  desc.add_options()("theta", po::value(&theta), "parameters v1,v2,... (default: the model's default θ)")(
      "w-train", po::value(&s.w_train), "training preference (default: the domain's)")(
      "lambda", po::value(&s.lambda)->default_value(s.lambda), "λ in [0, 1000000] of the RDF objective")(
      "out", po::value(&s.out)->required(), "output folder (created if missing)");
  po::variables_map vm;
  if (!Parse("export", "--domain D [--theta ...] --w-train W --pw SPEC --lambda L --out DIR", desc, args,
             &vm))
    return 0;
  auto domain = s.solver.MakeDomain();
  std::optional<Eigen::VectorXd> th;
  if (!theta.empty()) th = ParseTheta(theta, domain->model());
  const nlohmann::json j = ExportProblem(*domain, s.solver.domain, s, th);
  std::cout << "wrote " << j["files"].size() + 1 << " files to " << s.out
            << " (J_rdf = " << j["J_rdf"].get<double>() << ")\n";
  return 0;
}

}  // namespace rdfl::cli
