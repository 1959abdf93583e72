#include "autodiff/implicit_gradient.h"

#include "core/error.h"
#include "solvers/state_system.h"

namespace rdfl {

namespace {

// Runs f(row, entry, jet value) over P_θ evaluated with the given pass seeded.
template <class F>
void ForEachJetEntry(const ModelClass& model, const SeedPlan& plan, const Eigen::VectorXd& theta, int pass, F&& f) {
  const SparsityPattern& pat = *model.pattern();
  std::vector<Jet> theta_jet, values(pat.nnz(), Jet(0.0));
  plan.Seed(pass, theta, &theta_jet);
  model.Transitions(theta_jet.data(), values.data());
  for (int i = 0; i < pat.rows; ++i)
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) f(i, e, values[e]);
}

}  // namespace

Eigen::MatrixXd BellmanParameterJacobian(const ModelClass& model, const SeedPlan& plan,
                                         const Eigen::VectorXd& theta, const Eigen::VectorXd& V, double gamma) {
  const SparsityPattern& pat = *model.pattern();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(pat.rows, model.num_params());
  for (int pass = 0; pass < plan.num_passes(); ++pass) {
    ForEachJetEntry(model, plan, theta, pass, [&](int i, int e, const Jet& p) {
      const double v = gamma * V[pat.col[e]];
      plan.ForEachRowParam(i, pass, [&](int j, int slot) { B(i, j) += p.v[slot] * v; });
    });
  }
  return B;
}

Eigen::MatrixXd ImplicitQJacobian(const TransitionsD& P, const Eigen::VectorXd& pi, int m, double gamma,
                                  const SparseLu& A_lu, const Eigen::MatrixXd& B) {
  Eigen::MatrixXd X = B;
  std::vector<double> rhs, sol;
  for (Eigen::Index j = 0; j < B.cols(); ++j) {
    const Eigen::VectorXd piB = ApplyPolicy(pi, m, B.col(j));
    rhs.assign(piB.data(), piB.data() + piB.size());
    A_lu.Solve(rhs, &sol, false);
    X.col(j) += gamma * Multiply(P, Eigen::Map<const Eigen::VectorXd>(sol.data(), sol.size()));
  }
  return X;
}

Eigen::VectorXd AdjointSolve(const TransitionsD& P, const Eigen::VectorXd& pi, int m, double gamma,
                             const SparseLu& A_lu, const Eigen::VectorXd& g) {
  const Eigen::VectorXd Ptg = MultiplyTranspose(P, g);
  std::vector<double> rhs(Ptg.data(), Ptg.data() + Ptg.size()), sol;
  A_lu.Solve(rhs, &sol, true);
  return g + gamma * ApplyPolicyTranspose(pi, m, Eigen::Map<const Eigen::VectorXd>(sol.data(), sol.size()));
}

void AccumulateAdjointOuter(const SparsityPattern& pat, const Eigen::VectorXd& y, const Eigen::VectorXd& V,
                            double weight, std::vector<double>* z) {
  if (static_cast<int>(z->size()) != pat.nnz()) z->assign(pat.nnz(), 0.0);
  for (int i = 0; i < pat.rows; ++i) {
    const double wy = weight * y[i];
    if (wy == 0.0) continue;
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) (*z)[e] += wy * V[pat.col[e]];
  }
}

Eigen::VectorXd ContractTransitionDerivative(const ModelClass& model, const SeedPlan& plan,
                                             const Eigen::VectorXd& theta, const std::vector<double>& z) {
  const SparsityPattern& pat = *model.pattern();
  if (static_cast<int>(z.size()) != pat.nnz())
    throw InputError(Cat("adjoint weights have ", z.size(), " entries for a pattern of ", pat.nnz()));
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(model.num_params());
  for (int pass = 0; pass < plan.num_passes(); ++pass) {
    // Sum each row's Jet first, then scatter its slots to that row's parameters.
    int current_row = -1;
    Jet row_sum(0.0);
    auto flush = [&](int row) {
      plan.ForEachRowParam(row, pass, [&](int j, int slot) { grad[j] += row_sum.v[slot]; });
    };
    ForEachJetEntry(model, plan, theta, pass, [&](int i, int e, const Jet& p) {
      if (i != current_row) {
        if (current_row >= 0) flush(current_row);
        current_row = i;
        row_sum = Jet(0.0);
      }
      row_sum += z[e] * p;
    });
    if (current_row >= 0) flush(current_row);
  }
  return grad;
}

double ImplicitIdentityResidual(const TransitionsD& P, const Eigen::VectorXd& pi, int m, double gamma,
                                const Eigen::MatrixXd& X, const Eigen::MatrixXd& B) {
  double worst = 0.0;
  const double scale = std::max(1.0, B.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    const Eigen::VectorXd MX = X.col(j) - gamma * Multiply(P, ApplyPolicy(pi, m, X.col(j)));
    worst = std::max(worst, (MX - B.col(j)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

}  // namespace rdfl
