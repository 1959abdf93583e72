// The mountain-car model classes (`--domain-option model=…`, docs/domains/mountain-car.md,
// "Misspecified model classes"): every class and the coarse grid are stochastic models on
// the shared stencils, gradient-checked every way for DF and RDF, with a finite MLE.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "domains/mountain_car/mountain_car_domain.h"
#include "domains/mountain_car/mountain_car_tied_model.h"
#include "experiments/method/gradcheck.h"
#include "test/fixtures/gradient_report.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

struct ClassCase {
  std::string model;
  int model_nodes;
};
// Every model value, and the coarse tabular class.
const std::vector<ClassCase> kClasses{{"tabular", 15}, {"tabular", 7}, {"physics", 15}, {"tied", 15}};

// A small fine grid keeps each gradient check well under a second.
MountainCarOptions Options(const ClassCase& c, int true_nodes = 21) {
  MountainCarOptions o;
  o.model = c.model;
  o.model_nodes = c.model_nodes;
  o.true_nodes = true_nodes;
  return o;
}

// A θ strictly inside the box, far from the default in every coordinate.
Eigen::VectorXd InsideTheBox(const ModelClass& m, double t) {
  const Eigen::VectorXd lo = m.lower_bounds(), hi = m.upper_bounds();
  Eigen::VectorXd theta(lo.size());
  for (int j = 0; j < theta.size(); ++j)
    theta[j] = lo[j] + (hi[j] - lo[j]) * (0.5 + 0.45 * std::sin(t * (j + 1)));
  return theta;
}

}  // namespace

TEST_CASE("mountain car classes: DF and RDF gradients agree every way (FD, unrolled Jets) for every model" *
          doctest::test_suite("statistical")) {
  // The coarse class, and the others on their 15 × 15 grid; a 21 × 21 fine grid keeps
  // each check short (the default 81 × 81 one is checked for every model value, DF, by
  // test/domains/domain_options_test.cc). Tied logits on 7 × 7 are left out: that model never
  // reaches the goal, its J is flat in θ (|∇J| ~ 1e-10) and relative errors mean nothing.
  for (const ClassCase& c : std::vector<ClassCase>{{"tabular", 7}, {"physics", 15}, {"tied", 15}}) {
    const MountainCarDomain car(Options(c));
    const Preference w = ParsePreference(car.defaults().w_train, 2, "w");
    const PwOptions pw{car.defaults().pw, 3, QuadratureRule::kTrapezoid};
    for (const Eigen::VectorXd& theta : {car.model().default_theta(), InsideTheBox(car.model(), 1.3)}) {
      INFO("model=", c.model, " model_nodes=", c.model_nodes, " (DF) at ", theta.head(3).transpose());
      test::CheckCleanGradientReport(CheckGradient(car, DfTerms(w), theta, ObjectiveOptions{}));
    }
    INFO("model=", c.model, " model_nodes=", c.model_nodes, " (RDF)");
    test::CheckCleanGradientReport(CheckGradient(car, RdfTerms(MakeQuadrature(pw), w, 0.5),
                                                 car.model().default_theta(), ObjectiveOptions{}));
  }
}

TEST_CASE("mountain car classes: rows are stochastic on the shared stencils, which hold the true successor") {
  for (const auto& c : kClasses) {
    INFO("model=", c.model, " model_nodes=", c.model_nodes);
    const MountainCarDomain car(Options(c));
    const Grid& grid = car.model_grid();
    const auto& pat = *car.model().pattern();
    for (const Eigen::VectorXd& theta : {car.model().default_theta(), InsideTheBox(car.model(), 0.7),
                                         car.model().lower_bounds(), car.model().upper_bounds()}) {
      const TransitionsD P = car.model().Evaluate(theta);
      ValidateTransitions(P, 3, "mountain car model");
      for (int row = 0; row < pat.rows; ++row) {
        const bool goal = IsMountainCarGoalNode(grid, row / 3);
        CHECK(pat.row_ptr[row + 1] - pat.row_ptr[row] == (goal ? 0 : 9));
        double sum = 0.0;
        for (int e = pat.row_ptr[row]; e < pat.row_ptr[row + 1]; ++e) {
          CHECK(P.values[e] > 0.0);  // MLE takes the log of every sampled entry
          sum += P.values[e];
        }
        CHECK(sum == doctest::Approx(goal ? 0.0 : 1.0).epsilon(1e-13));
      }
    }
    // One physics step moves less than one cell of this grid: every node the true
    // successor interpolates onto lies in its row's 3 × 3 stencil.
    for (int s = 0; s < grid.num_nodes(); ++s) {
      if (IsMountainCarGoalNode(grid, s)) continue;
      const auto x = grid.Coordinates(s);
      for (int a = 0; a < 3; ++a) {
        const MountainCarStepResult r = MountainCarStep({x[0], x[1]}, a);
        const double next[2] = {std::min(r.next.position, 0.5), r.next.velocity};
        grid.Interpolate(next, Grid::Outside::kClamp,
                         [&](int node, double) { CHECK(pat.FindOrMinusOne(s * 3 + a, node) >= 0); });
      }
    }
  }
}

TEST_CASE("mountain car classes: tied rows share one distribution over block positions") {
  const MountainCarDomain car(Options({"tied", 15}));
  const auto& model = dynamic_cast<const MountainCarTiedModel&>(car.model());
  CHECK(model.num_params() == 9);
  const Eigen::VectorXd theta = InsideTheBox(model, 2.1);
  const TransitionsD P = model.Evaluate(theta);
  const Eigen::ArrayXd p = (theta.array() - theta.maxCoeff()).exp();
  for (int e = 0; e < P.pattern->nnz(); ++e)
    CHECK(P.values[e] == doctest::Approx(p[model.entry_offset()[e]] / p.sum()).epsilon(1e-13));
}

TEST_CASE("mountain car classes: the physics default is the true physics linearised at the valley floor") {
  const MountainCarDomain car(Options({"physics", 15}));
  const Grid& grid = car.model_grid();
  const auto& pat = *car.model().pattern();
  CHECK(car.model().num_params() == 3);
  const TransitionsD P = car.model().Evaluate(car.model().default_theta());
  int checked = 0;
  for (int s = 0; s < grid.num_nodes(); ++s) {
    const auto x = grid.Coordinates(s);
    if (std::abs(x[0] + M_PI / 6) > 0.15 || std::abs(x[1]) > 0.05) continue;  // near the floor
    for (int a = 0; a < 3; ++a) {
      // The kernel's mean node lies within half a cell of the true successor.
      const MountainCarStepResult r = MountainCarStep({x[0], x[1]}, a);
      double mean[2] = {0.0, 0.0};
      for (int e = pat.row_ptr[s * 3 + a]; e < pat.row_ptr[s * 3 + a + 1]; ++e) {
        const auto y = grid.Coordinates(pat.col[e]);
        for (int d = 0; d < 2; ++d) mean[d] += P.values[e] * y[d];
      }
      CHECK(std::abs(mean[0] - r.next.position) < 0.5 * grid.axis(0).step);
      CHECK(std::abs(mean[1] - r.next.velocity) < 0.5 * grid.axis(1).step);
      ++checked;
    }
  }
  CHECK(checked >= 9);
}

TEST_CASE("mountain car classes: MLE is finite, in the box and deterministic for every model") {
  for (const auto& c : kClasses) {
    INFO("model=", c.model, " model_nodes=", c.model_nodes);
    MountainCarOptions o = Options(c);
    o.mle_samples = 3000;
    const MountainCarDomain car(o);
    const Eigen::VectorXd theta = car.FitMle(3);
    REQUIRE(theta.size() == car.model().num_params());
    CHECK(theta.allFinite());
    CHECK((theta.array() >= car.model().lower_bounds().array()).all());
    CHECK((theta.array() <= car.model().upper_bounds().array()).all());
    CHECK(theta == car.FitMle(3));
  }
}

TEST_CASE("mountain car classes: model values and prior=uniform with the physics class are input errors") {
  RegisterBuiltinDomains();
  const auto bad_model = test::RunRdfl("gradcheck --domain mountain-car --domain-option model=spline");
  test::CheckOneLineInputError(bad_model, "model");
  CHECK(bad_model.err.find("tabular, physics, tied") != std::string::npos);
  const auto bad_prior = test::RunRdfl(
      "gradcheck --domain mountain-car --domain-option model=physics --domain-option prior=uniform");
  test::CheckOneLineInputError(bad_prior, "prior=uniform");
  DomainConfig config;
  config.Set("model", "tied");
  config.Set("prior", "uniform");  // the tied default is then the uniform one: equal logits
  const Eigen::VectorXd theta =
      DomainRegistry::Global().Create("mountain-car", config)->model().default_theta();
  CHECK((theta.array() == theta[0]).all());
}
