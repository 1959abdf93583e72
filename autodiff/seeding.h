#pragma once
// How the parameters of a model class are seeded into fixed-stride Jet passes.
//
// Dense: parameter j goes to pass j / kJetStride, slot j % kJetStride, so p parameters
// need ceil(p / stride) evaluations of P_θ (Ceres' DynamicAutoDiffCostFunction).
// Row-local: when the model declares which parameters each row of P_θ depends on, two
// parameters that never share a row can share a slot — a row's derivative in that slot
// then belongs to whichever of them the row depends on (Curtis–Powell–Reid column
// compression, by greedy colouring). A tabular model with thousands of per-row logits
// then needs as many passes as one row has parameters, not thousands / stride.
#include <Eigen/Core>
#include <vector>

#include "core/model_class.h"

namespace rdfl {

class SeedPlan {
 public:
  explicit SeedPlan(const ModelClass& model);

  int num_params() const { return num_params_; }
  int num_passes() const { return num_passes_; }
  bool row_local() const { return deps_ != nullptr; }
  int pass_of(int param) const { return color_[param] / kJetStride; }
  int slot_of(int param) const { return color_[param] % kJetStride; }

  // θ as Jets with the derivative slots of `pass` seeded.
  void Seed(int pass, const Eigen::VectorXd& theta, std::vector<Jet>* theta_jet) const;

  // Calls f(param, slot) for each parameter of `pass` that row i depends on.
  template <class F>
  void ForEachRowParam(int row, int pass, F&& f) const {
    if (deps_) {
      for (int k = deps_->row_ptr[row]; k < deps_->row_ptr[row + 1]; ++k) {
        const int j = deps_->param[k];
        if (pass_of(j) == pass) f(j, slot_of(j));
      }
    } else {
      const int begin = pass * kJetStride, end = std::min(num_params_, begin + kJetStride);
      for (int j = begin; j < end; ++j) f(j, j - begin);
    }
  }

 private:
  int num_params_ = 0;
  int num_passes_ = 0;
  const RowDependence* deps_ = nullptr;
  std::vector<int> color_;
};

}  // namespace rdfl
