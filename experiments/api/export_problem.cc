// rdfl export: the decision-focused problem at θ as Matrix Market files plus problem.json
// (J_rdf, its θ-gradient, and dJ_dP: its gradient in P_θ's entries),
// so that the RDF objective and its gradient can be recomputed outside rdfl (the export
// test does so with a dense implementation). Files (rows s·m + a, 1-based in the files):
//   P_model.mtx      (n·m) × n coordinate real general: P_θ
//   dP_model_J.mtx   the same pattern: ∂P_θ/∂θ_J, J = 0 … p−1 (from Jets)
//   P_true.mtx       (n_true·m) × n_true: P*
//   rewards.mtx      array (n·m) × K: the model MDP's reward bases; d0.mtx array n × 1
//   rewards_true.mtx, d0_true.mtx, q_lift.mtx (n_true × n)   only when the true MDP is finer
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/api/settings.h"
#include "experiments/io/file_output.h"
#include "experiments/io/version.h"
#include "experiments/method/result_json.h"

namespace rdfl::cli {

namespace {

// Each file is built in memory and written by WriteFileAtomic (its write errors, with
// their causes, are exit 2); a non-finite entry is exit 3 naming the file.
std::ostringstream MatrixText() {
  std::ostringstream out;
  out.precision(17);
  return out;
}

void Store(const std::filesystem::path& path, const std::ostringstream& text) {
  WriteFileAtomic(path.string(), text.str());
}

double Finite(double v, const std::filesystem::path& path) {
  if (!std::isfinite(v))
    throw NumericalError(Cat("export: ", path.filename().string(), " would hold ", v, " (not finite)"));
  return v;
}

void WriteCoordinate(const std::filesystem::path& path, const SparsityPattern& pattern,
                     const std::vector<double>& values, const std::string& comment) {
  std::ostringstream out = MatrixText();
  out << "%%MatrixMarket matrix coordinate real general\n% " << comment << "\n"
      << pattern.rows << " " << pattern.cols << " " << pattern.nnz() << "\n";
  for (int i = 0; i < pattern.rows; ++i)
    for (int e = pattern.row_ptr[i]; e < pattern.row_ptr[i + 1]; ++e)
      out << i + 1 << " " << pattern.col[e] + 1 << " " << Finite(values[e], path) << "\n";
  Store(path, out);
}

void WriteArray(const std::filesystem::path& path, const Eigen::MatrixXd& M, const std::string& comment) {
  std::ostringstream out = MatrixText();
  out << "%%MatrixMarket matrix array real general\n% " << comment << "\n"
      << M.rows() << " " << M.cols() << "\n";
  for (Eigen::Index j = 0; j < M.cols(); ++j)  // column-major, as the format requires
    for (Eigen::Index i = 0; i < M.rows(); ++i) out << Finite(M(i, j), path) << "\n";
  Store(path, out);
}

void WriteLift(const std::filesystem::path& path, const QLift& L) {
  std::ostringstream out = MatrixText();
  out << "%%MatrixMarket matrix coordinate real general\n% q_lift L: Q_true(x,a) = sum_s L(x,s) Q(s,a)\n"
      << L.rows() << " " << L.cols() << " " << L.nonZeros() << "\n";
  for (int x = 0; x < L.outerSize(); ++x)
    for (QLift::InnerIterator it(L, x); it; ++it)
      out << x + 1 << " " << it.col() + 1 << " " << Finite(it.value(), path) << "\n";
  Store(path, out);
}

// ∂P_θ/∂θ_j for every j, by Jet passes of kJetStride parameters.
std::vector<std::vector<double>> TransitionDerivatives(const ModelClass& model,
                                                       const Eigen::VectorXd& theta) {
  const int p = model.num_params(), nnz = model.pattern()->nnz();
  std::vector<std::vector<double>> dP(p, std::vector<double>(nnz));
  std::vector<Jet> theta_jet(p), values(nnz);
  for (int begin = 0; begin < p; begin += kJetStride) {
    for (int j = 0; j < p; ++j) {
      theta_jet[j] = Jet(theta[j]);
      if (j >= begin && j < begin + kJetStride) theta_jet[j].v[j - begin] = 1.0;
    }
    std::fill(values.begin(), values.end(), Jet(0.0));
    model.Transitions(theta_jet.data(), values.data());
    for (int j = begin; j < std::min(p, begin + kJetStride); ++j)
      for (int e = 0; e < nnz; ++e) dP[j][e] = values[e].v[j - begin];
  }
  return dP;
}

}  // namespace

nlohmann::json ExportProblem(const Domain& domain, const std::string& domain_name, const ExportSettings& s,
                             const std::optional<Eigen::VectorXd>& theta) {
  const ModelClass& model = domain.model();
  const Problem& problem = domain.problem();
  const Problem& truth = domain.true_problem();
  const QLift* lift = domain.q_lift();
  if (theta) model.CheckTheta(*theta, "--theta");
  const Eigen::VectorXd th = theta ? *theta : model.default_theta();
  const int K = problem.num_bases();
  const Preference wt =
      ParsePreference(s.w_train.empty() ? domain.defaults().w_train : s.w_train, K, "--w-train");
  const Quadrature q = MakeQuadrature(s.pw.Resolve(domain.defaults(), K, &wt), &wt);
  const double lam = ParseLambda(s.lambda, "--lambda");
  if (s.out.empty()) throw InputError("--out: give the output folder");
  ObjectiveOptions options = s.solver.Objective("ift");
  DecisionObjective objective(domain, MakeTerms(ObjectiveKind::kRdf, wt, q, lam), options);
  const ObjectiveValue value = objective.Evaluate(th, true);
  RequireFinite({{"J_rdf", value.value}, {"grad", ToJson(value.gradient)}}, "export");  // before any file

  const std::filesystem::path dir(s.out);
  CreateFolders(s.out);
  std::error_code ec;
  // problem.json is written last (atomically) and removed first, so a folder that has it
  // is complete even if an earlier export into it was killed midway.
  std::filesystem::remove(dir / "problem.json", ec);
  const TransitionsD P = model.Evaluate(th);
  WriteCoordinate(dir / "P_model.mtx", *P.pattern, P.values,
                  "model transitions P_theta, row s*m+a, column s'");
  const auto dP = TransitionDerivatives(model, th);
  for (int j = 0; j < model.num_params(); ++j)
    WriteCoordinate(dir / Cat("dP_model_", j, ".mtx"), *P.pattern, dP[j], Cat("dP_theta/dtheta_", j));
  const TransitionsD& P_true = domain.true_transitions();
  WriteCoordinate(dir / "P_true.mtx", *P_true.pattern, P_true.values, "true transitions P*, row x*m+a");
  WriteArray(dir / "rewards.mtx", problem.rewards, "reward bases of the model MDP, row s*m+a, column k");
  WriteArray(dir / "d0.mtx", problem.start, "start distribution of the model MDP");
  nlohmann::json files = {"P_model.mtx", "P_true.mtx", "rewards.mtx", "d0.mtx"};
  for (int j = 0; j < model.num_params(); ++j) files.push_back(Cat("dP_model_", j, ".mtx"));
  if (lift) {
    WriteArray(dir / "rewards_true.mtx", truth.rewards, "reward bases of the true MDP, row x*m+a, column k");
    WriteArray(dir / "d0_true.mtx", truth.start, "start distribution of the true MDP");
    WriteLift(dir / "q_lift.mtx", *lift);
    for (const char* f : {"rewards_true.mtx", "d0_true.mtx", "q_lift.mtx"}) files.push_back(f);
  }
  nlohmann::json W = nlohmann::json::array();
  for (const auto& p : q.points) W.push_back(ToJson(p));
  const auto names = model.param_names();
  nlohmann::json j = {
      {"domain", domain_name},
      {"domain_options", s.solver.domain_options},
      {"n", problem.num_states},
      {"m", problem.num_actions},
      {"K", K},
      {"p", model.num_params()},
      {"param_names", names},
      {"gamma", problem.gamma},
      {"tau", objective.tau()},
      {"theta", ToJson(th)},
      {"w_train", ToJson(wt)},
      {"W", W},
      {"weights", q.weights},
      {"pw", q.description},
      {"lambda", lam},
      {"J_rdf", value.value},
      {"grad", ToJson(value.gradient)},
      {"dJ_dP", value.transition_gradient},
      {"files", files},
      {"lift", lift != nullptr},
      {"n_true", truth.num_states},
      {"convention",
       "Matrix Market indices are 1-based; state-action row i = s*m + a (0-based). Planner: soft Bellman on "
       "the model "
       "MDP, Q = R_w + gamma P_model V, V(s) = tau*logsumexp_a(Q(s,a)/tau) at the fixed point, R_w = sum_k "
       "w_k "
       "rewards(:,k) for a preference w (a K-vector on the simplex). Deployed policy pi = softmax(Q/tau)" +
           std::string(lift ? " of the lifted Q_true = q_lift * Q (per action), on the true MDP (P_true, "
                              "rewards_true, d0_true)"
                            : " on the true MDP P_true (same states, rewards.mtx, d0.mtx)") +
           ". J_w = d0' V^pi (d0_true with a lift) with V^pi = (I - gamma P_pi)^-1 r_pi: the return WITHOUT "
           "the entropy term. "
           "J_rdf = sum_i weights[i] J_{W[i]} + lambda J_{w_train}; grad = dJ_rdf/dtheta (dP_model_J = "
           "dP/dtheta_J); dJ_dP[e] = dJ_rdf/dP_model at the e-th entry of P_model.mtx (file order), so "
           "grad_J = sum_e dJ_dP[e] dP_model_J[e]."}};
  Stamp(j);
  RequireFinite(j, "export problem.json");
  WriteFileAtomic((dir / "problem.json").string(), j.dump(2) + "\n");
  return j;
}

}  // namespace rdfl::cli
