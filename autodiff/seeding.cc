#include "autodiff/seeding.h"

#include <algorithm>

#include "core/error.h"

namespace rdfl {

SeedPlan::SeedPlan(const ModelClass& model)
    : num_params_(model.num_params()), deps_(model.row_dependence()), color_(model.num_params()) {
  if (!deps_) {
    for (int j = 0; j < num_params_; ++j) color_[j] = j;
  } else {
    const int rows = model.pattern()->rows;
    if (static_cast<int>(deps_->row_ptr.size()) != rows + 1)
      throw InputError(Cat("model row_dependence: row_ptr must have ", rows + 1, " entries"));
    std::vector<std::vector<int>> rows_of(num_params_);
    for (int i = 0; i < rows; ++i)
      for (int k = deps_->row_ptr[i]; k < deps_->row_ptr[i + 1]; ++k) {
        const int j = deps_->param[k];
        if (j < 0 || j >= num_params_)
          throw InputError(Cat("model row_dependence: row ", i, " names parameter ", j, " of ", num_params_));
        rows_of[j].push_back(i);
      }
    // Greedy colouring: a parameter takes the smallest colour no parameter of its rows has.
    std::vector<std::vector<int>> colors_in_row(rows);
    std::vector<int> forbidden;
    for (int j = 0; j < num_params_; ++j) {
      forbidden.clear();
      for (int i : rows_of[j])
        forbidden.insert(forbidden.end(), colors_in_row[i].begin(), colors_in_row[i].end());
      std::sort(forbidden.begin(), forbidden.end());
      int c = 0;
      for (int f : forbidden) {
        if (f == c)
          ++c;
        else if (f > c)
          break;
      }
      color_[j] = c;
      for (int i : rows_of[j]) colors_in_row[i].push_back(c);
    }
  }
  const int max_color = num_params_ ? *std::max_element(color_.begin(), color_.end()) : -1;
  num_passes_ = (max_color + kJetStride) / kJetStride;
}

void SeedPlan::Seed(int pass, const Eigen::VectorXd& theta, std::vector<Jet>* theta_jet) const {
  theta_jet->assign(num_params_, Jet(0.0));
  for (int j = 0; j < num_params_; ++j) {
    (*theta_jet)[j] = Jet(theta[j]);
    if (pass_of(j) == pass) (*theta_jet)[j].v[slot_of(j)] = 1.0;
  }
}

}  // namespace rdfl
