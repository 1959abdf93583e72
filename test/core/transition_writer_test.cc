// The checked way a model class writes P_θ (core/transition_writer.h) and the macros
// that turn one TransitionsT template into the double and Jet overloads
// (core/model_class.h): an entry outside the pattern is a NumericalError naming the
// class, the state, action and column, in both scalars; the macro leaves the access
// specifier where it found it.
#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/model_class.h"

using namespace rdfl;

namespace {

// Two states, two actions; row 3 (s=1, a=1) lacks column 1 in the pattern. With
// `stray` the model writes P(s'=1 | s=1, a=1) anyway.
class StrayModel final : public ModelClass {
  // Placed in the class's private part on purpose: the members it declares are private
  // here, and so must everything that follows stay (the old macro ended with public:).
  RDFL_MODEL_CLASS_SCALARS()
  int hidden_ = 0;

 public:
  explicit StrayModel(bool stray) : stray_(stray) {
    pattern_ = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(2, {{0, 1}, {0, 1}, {0, 1}, {0}}));
  }
  int num_params() const override { return 1; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(1, -1.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, 1.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Zero(1); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

 private:
  bool stray_;
  std::shared_ptr<const SparsityPattern> pattern_;
};

template <class T>
void StrayModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  out.Clear();
  for (int row = 0; row < 3; ++row) {
    out.At(row, 0) = 0.5 + 0.1 * theta[0];
    out.Add(row, 1, 0.5 - 0.1 * theta[0]);
  }
  out.At(3, 0) = T(1.0);
  if (stray_) out.Add(3, 1, T(0.0));
}
RDFL_DEFINE_MODEL_CLASS_SCALARS(StrayModel)

template <class C, class = void>
struct HiddenIsAccessible : std::false_type {};
template <class C>
struct HiddenIsAccessible<C, std::void_t<decltype(std::declval<C&>().hidden_)>> : std::true_type {};
static_assert(!HiddenIsAccessible<StrayModel>::value,
              "RDFL_MODEL_CLASS_SCALARS must not change the access of the members after it");

void CheckNamesTheEntry(const std::string& message) {
  INFO(message);
  CHECK(message.find("StrayModel writes P(s'=1 | s=1, a=1) (row 3, column 1)") != std::string::npos);
  CHECK(message.find("not in its sparsity pattern") != std::string::npos);
  CHECK(message.find("row 3 holds 1 columns in [0, 0]") != std::string::npos);
  CHECK(message.find('\n') == std::string::npos);
}

}  // namespace

TEST_CASE("transition writer: an entry outside the pattern is an error naming it, in double and in Jet") {
  const StrayModel good(false), stray_model(true);
  const ModelClass& stray = stray_model;  // the overrides are private here: reached through the base
  const ModelClass& base = good;          // the overrides are reached through the base class
  const TransitionsD P = base.Evaluate(Eigen::VectorXd::Constant(1, 0.5));
  CHECK(P.values == std::vector<double>{0.55, 0.45, 0.55, 0.45, 0.55, 0.45, 1.0});

  const double theta = 0.5;
  std::vector<double> values(7, -1.0);
  CHECK_THROWS_AS(stray.Transitions(&theta, values.data()), NumericalError);
  try {
    stray.Transitions(&theta, values.data());
  } catch (const NumericalError& e) {
    CheckNamesTheEntry(e.what());
  }
  const Jet jtheta(0.5, 0);
  std::vector<Jet> jvalues(7);
  CHECK_THROWS_AS(stray.Transitions(&jtheta, jvalues.data()), NumericalError);
  try {
    stray.Transitions(&jtheta, jvalues.data());
  } catch (const NumericalError& e) {
    CheckNamesTheEntry(e.what());
  }
}

TEST_CASE("transition writer: At, InRow and Entry refuse every index outside the pattern") {
  const SparsityPattern pattern = SparsityPattern::FromRows(3, {{0, 2}, {1}});
  std::vector<double> values(pattern.nnz() + 1, 7.0);  // one guard entry past the end
  TransitionWriter<double> out(pattern, values.data(), "Probe");
  out.Clear();
  out.At(0, 2) = 0.25;
  out.InRow(1, 0) = 0.5;
  out.Entry(0) = 0.125;
  CHECK(values == std::vector<double>{0.125, 0.25, 0.5, 7.0});
  for (const auto& [row, column] :
       std::vector<std::pair<int, int>>{{0, 1}, {1, 0}, {1, 2}, {-1, 0}, {2, 0}, {0, 3}})
    CHECK_THROWS_AS(out.At(row, column), NumericalError);
  for (const auto& [row, k] : std::vector<std::pair<int, int>>{{0, 2}, {1, 1}, {1, -1}, {2, 0}, {-1, 0}})
    CHECK_THROWS_AS(out.InRow(row, k), NumericalError);
  for (int e : {-1, 3, 4}) CHECK_THROWS_AS(out.Entry(e), NumericalError);
  CHECK(values[3] == 7.0);  // nothing was written past the pattern
  CHECK_THROWS_WITH_AS(out.Entry(3), "Probe writes entry 3 of a pattern with 3 entries (valid: 0..2)",
                       NumericalError);
}
