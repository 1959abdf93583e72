// rdfl export, checked by recomputing J_rdf and its gradient from the exported files
// alone with a dense, straightforward implementation (soft value iteration, dense LU):
// nothing of rdfl's planner, evaluator or gradient code is used on this side.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "domains/builtin.h"
#include "experiments/cli/commands.h"

namespace {

// A Matrix Market file (coordinate or array, real general) as a dense matrix.
Eigen::MatrixXd ReadMtx(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot read ", path.string());
  std::string header, line;
  std::getline(in, header);
  const bool coordinate = header.find("coordinate") != std::string::npos;
  while (std::getline(in, line) && line[0] == '%') {
  }
  std::istringstream size(line);
  long rows = 0, cols = 0, nnz = 0;
  size >> rows >> cols;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rows, cols);
  if (coordinate) {
    size >> nnz;
    for (long k = 0; k < nnz; ++k) {
      long i, j;
      double v;
      in >> i >> j >> v;
      M(i - 1, j - 1) += v;
    }
  } else {
    for (long j = 0; j < cols; ++j)
      for (long i = 0; i < rows; ++i) in >> M(i, j);
  }
  return M;
}

struct Exported {
  nlohmann::json problem;
  Eigen::MatrixXd P, P_true, rewards, rewards_true, d0_true, L;
  std::vector<Eigen::MatrixXd> dP;
  std::vector<std::pair<long, long>> P_entries;  // P_model.mtx's (row, col), 0-based, in file order
};

std::vector<std::pair<long, long>> MtxEntries(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line[0] == '%') {
  }
  std::istringstream size(line);
  long rows = 0, cols = 0, nnz = 0;
  size >> rows >> cols >> nnz;
  std::vector<std::pair<long, long>> out;
  for (long k = 0; k < nnz; ++k) {
    long i, j;
    double v;
    in >> i >> j >> v;
    out.emplace_back(i - 1, j - 1);
  }
  return out;
}

Exported Load(const std::filesystem::path& dir) {
  Exported e;
  std::ifstream in(dir / "problem.json");
  in >> e.problem;
  e.P = ReadMtx(dir / "P_model.mtx");
  e.P_entries = MtxEntries(dir / "P_model.mtx");
  e.P_true = ReadMtx(dir / "P_true.mtx");
  const bool lift = e.problem["lift"].get<bool>();
  e.rewards_true = ReadMtx(dir / (lift ? "rewards_true.mtx" : "rewards.mtx"));
  e.rewards = ReadMtx(dir / "rewards.mtx");
  e.d0_true = ReadMtx(dir / (lift ? "d0_true.mtx" : "d0.mtx"));
  if (lift) e.L = ReadMtx(dir / "q_lift.mtx");
  for (int j = 0; j < e.problem["p"].get<int>(); ++j)
    e.dP.push_back(ReadMtx(dir / ("dP_model_" + std::to_string(j) + ".mtx")));
  return e;
}

Eigen::VectorXd Vec(const nlohmann::json& j) {
  if (j.is_number()) return Eigen::VectorXd::Constant(1, j.get<double>());
  Eigen::VectorXd v(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) v[k] = j[k].get<double>();
  return v;
}

// J_w by the exported convention: soft value iteration on the model, softmax policy of
// (lifted) Q, exact dense policy evaluation in the true MDP, no entropy term.
double DenseReturn(const Exported& e, const Eigen::MatrixXd& P, const Eigen::VectorXd& w) {
  const int m = e.problem["m"], n = e.problem["n"], n_true = e.problem["n_true"];
  const double gamma = e.problem["gamma"], tau = e.problem["tau"];
  const Eigen::VectorXd R = e.rewards * w, R_true = e.rewards_true * w;
  Eigen::VectorXd V = Eigen::VectorXd::Zero(n), Q;
  for (int it = 0; it < 200000; ++it) {
    Q = R + gamma * P * V;
    Eigen::VectorXd next(n);
    for (int s = 0; s < n; ++s) {
      const double top = Q.segment(s * m, m).maxCoeff();
      next[s] = top + tau * std::log((((Q.segment(s * m, m).array() - top) / tau).exp()).sum());
    }
    const double change = (next - V).cwiseAbs().maxCoeff();
    V = next;
    if (change <= 1e-14 * std::max(1.0, V.cwiseAbs().maxCoeff())) break;
  }
  Q = R + gamma * P * V;
  Eigen::VectorXd Qt(n_true * m);
  for (int x = 0; x < n_true; ++x)
    for (int a = 0; a < m; ++a) {
      if (e.L.size() == 0) {
        Qt[x * m + a] = Q[x * m + a];
      } else {
        double acc = 0.0;
        for (int s = 0; s < n; ++s) acc += e.L(x, s) * Q[s * m + a];
        Qt[x * m + a] = acc;
      }
    }
  Eigen::MatrixXd P_pi = Eigen::MatrixXd::Zero(n_true, n_true);
  Eigen::VectorXd r_pi = Eigen::VectorXd::Zero(n_true);
  for (int x = 0; x < n_true; ++x) {
    const double top = Qt.segment(x * m, m).maxCoeff();
    const Eigen::ArrayXd p = ((Qt.segment(x * m, m).array() - top) / tau).exp();
    for (int a = 0; a < m; ++a) {
      const double pi = p[a] / p.sum();
      r_pi[x] += pi * R_true[x * m + a];
      P_pi.row(x) += pi * e.P_true.row(x * m + a);
    }
  }
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n_true, n_true) - gamma * P_pi;
  const Eigen::VectorXd V_pi = A.partialPivLu().solve(r_pi);
  return e.d0_true.col(0).dot(V_pi);
}

double DenseRdf(const Exported& e, const Eigen::MatrixXd& P) {
  double J = 0.0;
  const auto& W = e.problem["W"];
  for (std::size_t k = 0; k < W.size(); ++k)
    J += e.problem["weights"][k].get<double>() * DenseReturn(e, P, Vec(W[k]));
  return J + e.problem["lambda"].get<double>() * DenseReturn(e, P, Vec(e.problem["w_train"]));
}

void CheckExport(const std::vector<std::string>& args, const std::string& folder) {
  rdfl::RegisterBuiltinDomains();
  const auto dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::remove_all(dir);
  std::vector<std::string> all = args;
  all.insert(all.end(), {"--out", dir.string()});
  REQUIRE(rdfl::cli::RunExport(all) == 0);
  const Exported e = Load(dir);
  const double J = DenseRdf(e, e.P);
  const double J_rdfl = e.problem["J_rdf"];
  CHECK(std::abs(J - J_rdfl) <= 1e-9 * std::max(1.0, std::abs(J)));
  // The gradient: central differences of the dense J_rdf along P + h ∂P/∂θ_j (a path with
  // the right tangent, so the difference quotient tends to ∂J/∂θ_j with O(h²) error).
  const Eigen::VectorXd grad = Vec(e.problem["grad"]);
  REQUIRE(grad.size() == static_cast<Eigen::Index>(e.dP.size()));
  const double h = 1e-5;
  Eigen::VectorXd fd(grad.size());
  for (std::size_t j = 0; j < e.dP.size(); ++j)
    fd[j] = (DenseRdf(e, e.P + h * e.dP[j]) - DenseRdf(e, e.P - h * e.dP[j])) / (2 * h);
  const double scale = std::max(grad.cwiseAbs().maxCoeff(), fd.cwiseAbs().maxCoeff());
  INFO("rdfl grad ", grad.transpose(), " vs dense FD ", fd.transpose());
  CHECK(scale > 0.0);
  CHECK((grad - fd).cwiseAbs().maxCoeff() / scale <= 1e-6);
  // dJ_dP: one entry per P_model.mtx entry, each the dense central difference of J_rdf in
  // that entry of P alone, and contracted with the exported dP/dθ_j it is the gradient.
  const Eigen::VectorXd dJ_dP = Vec(e.problem["dJ_dP"]);
  REQUIRE(dJ_dP.size() == static_cast<Eigen::Index>(e.P_entries.size()));
  Eigen::VectorXd fd_P(dJ_dP.size()), contracted = Eigen::VectorXd::Zero(grad.size());
  for (Eigen::Index k = 0; k < dJ_dP.size(); ++k) {
    const auto [i, j] = e.P_entries[k];
    Eigen::MatrixXd plus = e.P, minus = e.P;
    plus(i, j) += h;
    minus(i, j) -= h;
    fd_P[k] = (DenseRdf(e, plus) - DenseRdf(e, minus)) / (2 * h);
    for (std::size_t t = 0; t < e.dP.size(); ++t) contracted[t] += dJ_dP[k] * e.dP[t](i, j);
  }
  const double scale_P = std::max(dJ_dP.cwiseAbs().maxCoeff(), fd_P.cwiseAbs().maxCoeff());
  CHECK(scale_P > 0.0);
  CHECK((dJ_dP - fd_P).cwiseAbs().maxCoeff() / scale_P <= 1e-6);
  CHECK((contracted - grad).cwiseAbs().maxCoeff() <= 1e-10 * grad.cwiseAbs().maxCoeff());
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST_CASE("rdfl export: J_rdf and its gradient recomputed from the files by a dense implementation") {
  CheckExport({"--domain", "navigation", "--domain-option", "size=4", "--w-train", "0.7", "--pw",
               "uniform:0.2:1", "--pw-points", "5", "--lambda", "0.5"},
              "rdfl_export_test_navigation");
}

TEST_CASE("rdfl export: a domain with a finer true MDP writes and uses the lift") {
  CheckExport({"--domain", "aggregated-ring", "--w-train", "0.6", "--pw", "uniform:0.3:1", "--pw-points", "3",
               "--lambda", "1"},
              "rdfl_export_test_lift");
}
