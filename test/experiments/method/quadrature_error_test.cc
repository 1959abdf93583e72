// The P(w) quadrature error estimate (experiments/method/quadrature_error.h) against the true
// error, measured with a fine composite Gauss reference, on the four paper-style domains at
// their default θ and at random θ in the box: the estimate must not underestimate the
// true error by more than 2× (issue #18), and --pw-tolerance's choice must meet it.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/method/quadrature_error.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

// The model's default θ and `count` θ drawn uniformly in its box (seed 7).
std::vector<Eigen::VectorXd> DefaultAndRandomThetas(const ModelClass& model, int count) {
  std::vector<Eigen::VectorXd> thetas = {model.default_theta()};
  std::mt19937_64 rng(7);
  for (int r = 0; r < count; ++r) {
    Eigen::VectorXd th(model.num_params());
    for (int j = 0; j < th.size(); ++j)
      th[j] = std::uniform_real_distribution<double>(model.lower_bounds()[j], model.upper_bounds()[j])(rng);
    thetas.push_back(th);
  }
  return thetas;
}

// "uniform:LO:HI" as the union of `pieces` equal sub-intervals (the union weights pieces
// by length, so this is the same distribution), each integrated by 16-point Gauss.
QuadratureTerm Reference(const Domain& domain, double lo, double hi, int pieces, const Preference& wt,
                         const Eigen::VectorXd& theta, const ObjectiveOptions& options) {
  PwOptions pw;
  pw.spec.clear();
  for (int i = 0; i < pieces; ++i)
    pw.spec +=
        Cat(i ? "+" : "", "uniform:", lo + (hi - lo) * i / pieces, ":", lo + (hi - lo) * (i + 1) / pieces);
  pw.rule = QuadratureRule::kGauss;
  return EvaluateQuadratureTerm(domain, pw, 16, wt, theta, options);
}

struct Case {
  std::string domain;
  double lo, hi;
  int pieces, random_thetas;
};

}  // namespace

TEST_CASE("quadrature error: the estimate never underestimates the true error by more than 2x" *
          doctest::test_suite("statistical")) {
  RegisterBuiltinDomains();
  // The toy's J_w switches policy sharply in w (its 401-point trapezoid and 64-point Gauss
  // differ by 44 % in the gradient), so its reference needs many pieces.
  const std::vector<Case> cases = {{"toy", 0.5, 1.0, 64, 2},
                                   {"cancer", 0.5, 1.0, 8, 1},
                                   {"mountain-car", 0.75, 1.0, 4, 0},
                                   {"navigation", 0.2, 1.0, 8, 2}};
  const ObjectiveOptions options;
  int rows = 0, resolved = 0;
  std::map<std::string, int> unresolved;
  for (const Case& c : cases) {
    auto domain = DomainRegistry::Global().Create(c.domain);
    const ModelClass& model = domain->model();
    const Preference wt = ParsePreference(domain->defaults().w_train, 2, "w_train");
    const std::vector<Eigen::VectorXd> thetas = DefaultAndRandomThetas(model, c.random_thetas);
    for (const Eigen::VectorXd& theta : thetas) {
      const QuadratureTerm reference = Reference(*domain, c.lo, c.hi, c.pieces, wt, theta, options);
      for (QuadratureRule rule :
           {QuadratureRule::kTrapezoid, QuadratureRule::kGauss, QuadratureRule::kClenshawCurtis}) {
        PwOptions pw;
        pw.spec = Cat("uniform:", c.lo, ":", c.hi);
        pw.rule = rule;
        std::vector<QuadratureTerm> ladder;
        for (int n = 2; n <= 33; n = NextLadderPoints(n))
          ladder.push_back(EvaluateQuadratureTerm(*domain, pw, n, wt, theta, options));
        for (std::size_t k = 0; k + 2 < ladder.size(); ++k) {
          const QuadratureErrorEstimate e = EstimateFromLadder(ladder[k], ladder[k + 1], ladder[k + 2]);
          const double true_value = RelativeDifference(ladder[k].value, reference.value);
          const double true_gradient = RelativeDifference(ladder[k].gradient, reference.gradient);
          INFO(c.domain, " ", ToString(rule), " n=", ladder[k].points, " value: true ", true_value, " est ",
               e.value, "; gradient: true ", true_gradient, " est ", e.gradient);
          // 1e-10: below it the solver's own tolerance (1e-12 per fixed point) and the
          // reference's error dominate, and no rule is distinguishable from another.
          CHECK(true_value <= 2.0 * e.value + 1e-10);
          CHECK(true_gradient <= 2.0 * e.gradient + 1e-10);
          ++rows;
          if (std::isfinite(e.Max()) && true_value > 1e-8) ++resolved;
          if (!std::isfinite(e.Max())) ++unresolved[c.domain];
          // Not vacuous: on the smooth domains, the high-order rules resolve from 9 points on.
          if (c.domain != "toy" && rule != QuadratureRule::kTrapezoid && ladder[k].points >= 9)
            CHECK(std::isfinite(e.Max()));
        }
      }
    }
  }
  for (const auto& [name, count] : unresolved) MESSAGE(name, ": ", count, " rows unresolved (estimate +inf)");
  MESSAGE(rows, " (domain, θ, rule, n) rows checked, ", resolved,
          " resolved with a true value error above 1e-8");
  CHECK(resolved >= rows / 4);  // and a quarter of all rows give a finite estimate of a visible error
}

TEST_CASE("quadrature error: --pw-tolerance's choice meets the tolerance against the reference" *
          doctest::test_suite("statistical")) {
  RegisterBuiltinDomains();
  auto domain = DomainRegistry::Global().Create("navigation");
  const Preference wt = ParsePreference(domain->defaults().w_train, 2, "w_train");
  const Eigen::VectorXd theta = domain->model().default_theta();
  const ObjectiveOptions options;
  const QuadratureTerm reference = Reference(*domain, 0.2, 1.0, 8, wt, theta, options);
  for (QuadratureRule rule :
       {QuadratureRule::kGauss, QuadratureRule::kClenshawCurtis, QuadratureRule::kTrapezoid})
    for (double tolerance : {1e-2, 1e-4, 1e-6}) {
      PwOptions pw;
      pw.spec = "uniform:0.2:1";
      pw.rule = rule;
      if (rule == QuadratureRule::kTrapezoid && tolerance < 1e-5)
        continue;  // O(n⁻²): beyond the ladder's cap
      const QuadratureChoice choice = ChooseQuadrature(*domain, pw, tolerance, wt, theta, options);
      const QuadratureTerm chosen = EvaluateQuadratureTerm(*domain, pw, choice.pw.points, wt, theta, options);
      INFO(ToString(rule), " tolerance ", tolerance, ": ", choice.pw.points, " points, estimate ",
           choice.estimate.Max());
      CHECK(choice.estimate.Max() <= tolerance);
      CHECK(RelativeDifference(chosen.value, reference.value) <= 2.0 * tolerance);
      CHECK(RelativeDifference(chosen.gradient, reference.gradient) <= 2.0 * tolerance);
      CHECK(choice.ladder.front() == 2);
    }
}

TEST_CASE("quadrature error: refusals name --pw-tolerance") {
  RegisterBuiltinDomains();
  auto domain = DomainRegistry::Global().Create("navigation");
  const Preference wt = ParsePreference("1", 2, "w_train");
  const Eigen::VectorXd theta = domain->model().default_theta();
  PwOptions pw;
  pw.spec = "points:0.2,0.6";
  CHECK(test::MessageOf<InputError>([&] {
          ChooseQuadrature(*domain, pw, 1e-3, wt, theta, {});
        }).find("--pw-tolerance: P(w) 'points:0.2,0.6' has fixed nodes") != std::string::npos);
  pw.spec = "uniform:0.2:1";
  for (double bad : {0.0, -1.0, 1.0, std::nan("")})
    CHECK(test::MessageOf<InputError>([&] {
            ChooseQuadrature(*domain, pw, bad, wt, theta, {});
          }).find("--pw-tolerance: must be in (0, 1)") != std::string::npos);
  pw.rule = QuadratureRule::kTrapezoid;
  CHECK(test::MessageOf<NumericalError>([&] {
          ChooseQuadrature(*domain, pw, 1e-13, wt, theta, {});
        }).find("loosen the tolerance or choose another --pw-rule") != std::string::npos);
}

TEST_CASE("quadrature error: train --pw-tolerance records its choice, and refuses what it cannot do") {
  const auto r = test::RunRdfl(
      "train --domain navigation --method rdf --pw-rule gauss --pw-tolerance 1e-3 --restarts 1 --iterations "
      "5 --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& q = j.at("training_quadrature");
  CHECK(q.at("rule") == "gauss");
  CHECK(q.at("estimated_rel_error_value").get<double>() <= 1e-3);
  CHECK(q.at("estimated_rel_error_gradient").get<double>() <= 1e-3);
  CHECK(q.at("ladder").at(0) == 2);
  // 5 evaluations with a re-choice every 20: the start's choice and the final one at θ.
  CHECK(q.at("choices") == 2);
  CHECK(j.at("settings").at("pw_tolerance") == 1e-3);
  const std::string t = "train --domain navigation --iterations 1 --restarts 1 ";
  test::CheckOneLineInputError(test::RunRdfl(t + "--method df --pw-tolerance 1e-3"),
                               "--pw-tolerance: applies to --method rdf only");
  test::CheckOneLineInputError(test::RunRdfl(t + "--method rdf --pw points:0.3,0.7 --pw-tolerance 1e-3"),
                               "--pw-tolerance: P(w) 'points:0.3,0.7' has fixed nodes");
  for (const char* bad : {"0", "1", "-1e-3", "nan", "x"})
    test::CheckOneLineInputError(test::RunRdfl(t + "--method rdf --pw-tolerance " + bad), "--pw-tolerance");
  test::CheckOneLineInputError(test::RunRdfl(t + "--method rdf --pw-tolerance 1e-3 --pw-reestimate-every 0"),
                               "--pw-reestimate-every");
}

TEST_CASE(
    "quadrature error: the adaptive rule's estimate never underestimates the true error by more than 2x" *
    doctest::test_suite("statistical")) {
  RegisterBuiltinDomains();
  // As the ladder's test: the same references; tolerances from loose to tight. On the toy
  // J_w switches policy sharply in w: the rule must either keep bisecting there (its
  // smallest piece far below the interval) and stay honest, or stop at the piece budget
  // with a NumericalError (the honest "unresolved"), never return a silent underestimate.
  const std::vector<Case> cases = {{"toy", 0.5, 1.0, 64, 2},
                                   {"cancer", 0.5, 1.0, 8, 0},
                                   {"mountain-car", 0.75, 1.0, 4, 0},
                                   {"navigation", 0.2, 1.0, 8, 2}};
  const ObjectiveOptions options;
  int rows = 0, visible = 0, budget_stops = 0;
  for (const Case& c : cases) {
    auto domain = DomainRegistry::Global().Create(c.domain);
    const ModelClass& model = domain->model();
    const Preference wt = ParsePreference(domain->defaults().w_train, 2, "w_train");
    const std::vector<Eigen::VectorXd> thetas = DefaultAndRandomThetas(model, c.random_thetas);
    for (const Eigen::VectorXd& theta : thetas) {
      const QuadratureTerm reference = Reference(*domain, c.lo, c.hi, c.pieces, wt, theta, options);
      PwOptions pw;
      pw.spec = Cat("uniform:", c.lo, ":", c.hi);
      pw.rule = QuadratureRule::kAdaptive;
      for (double tolerance : {1e-2, 1e-4}) {
        QuadratureChoice choice;
        try {
          choice = ChooseAdaptiveQuadrature(*domain, pw, tolerance, wt, theta, options);
        } catch (const NumericalError& e) {
          MESSAGE(c.domain, " tolerance ", tolerance, ": ", e.what());
          CHECK(std::string(e.what()).find("adaptive rule's estimated error") != std::string::npos);
          ++budget_stops;
          break;
        }
        const QuadratureTerm chosen =
            EvaluateQuadratureTerm(*domain, choice.pw, choice.pieces, wt, theta, options);
        const double true_value = RelativeDifference(chosen.value, reference.value);
        const double true_gradient = RelativeDifference(chosen.gradient, reference.gradient);
        double smallest = c.hi - c.lo;
        for (const auto& breaks : choice.pw.pieces)
          for (std::size_t i = 1; i < breaks.size(); ++i)
            smallest = std::min(smallest, breaks[i] - breaks[i - 1]);
        INFO(c.domain, " tolerance ", tolerance, ": ", choice.pieces, " pieces (smallest ", smallest,
             "), value: true ", true_value, " est ", choice.estimate.value, "; gradient: true ",
             true_gradient, " est ", choice.estimate.gradient);
        CHECK(choice.estimate.Max() <= tolerance);
        CHECK(chosen.nodes == choice.nodes);
        CHECK(true_value <= 2.0 * choice.estimate.value + 1e-10);
        CHECK(true_gradient <= 2.0 * choice.estimate.gradient + 1e-10);
        if (c.domain == "toy" && theta == model.default_theta())
          MESSAGE("toy default theta, tolerance ", tolerance, ": ", choice.pieces, " pieces, smallest ",
                  smallest, ", gradient est ", choice.estimate.gradient, " true ", true_gradient);
        ++rows;
        if (true_value > 1e-8 || true_gradient > 1e-8) ++visible;
      }
    }
  }
  // Beta densities with an exponent in (1, 2) have an infinite derivative at the end (the
  // adaptive rule multiplies the density in; docs/math.md): the estimate must stay honest
  // there too. Reference: 64-point Gauss–Jacobi, which carries the density exactly.
  for (const std::string domain_name : {"navigation"})
    for (const std::string spec : {"beta:1.5:3:0.5:1", "beta:2:1.2:0.2:1"}) {
      auto domain = DomainRegistry::Global().Create(domain_name);
      const Preference wt = ParsePreference(domain->defaults().w_train, 2, "w_train");
      const Eigen::VectorXd theta = domain->model().default_theta();
      PwOptions pw;
      pw.spec = spec;
      pw.rule = QuadratureRule::kGauss;
      const QuadratureTerm reference = EvaluateQuadratureTerm(*domain, pw, 64, wt, theta, options);
      pw.rule = QuadratureRule::kAdaptive;
      for (double tolerance : {1e-2, 1e-4}) {
        const QuadratureChoice choice = ChooseAdaptiveQuadrature(*domain, pw, tolerance, wt, theta, options);
        const QuadratureTerm chosen =
            EvaluateQuadratureTerm(*domain, choice.pw, choice.pieces, wt, theta, options);
        const double true_value = RelativeDifference(chosen.value, reference.value);
        const double true_gradient = RelativeDifference(chosen.gradient, reference.gradient);
        INFO(domain_name, " ", spec, " tolerance ", tolerance, ": ", choice.pieces, " pieces, value: true ",
             true_value, " est ", choice.estimate.value, "; gradient: true ", true_gradient, " est ",
             choice.estimate.gradient);
        CHECK(true_value <= 2.0 * choice.estimate.value + 1e-10);
        CHECK(true_gradient <= 2.0 * choice.estimate.gradient + 1e-10);
        ++rows;
      }
    }
  MESSAGE(rows, " adaptive (domain, θ, tolerance) rows checked, ", visible, " with a visible true error, ",
          budget_stops, " stopped at the piece budget");
  CHECK(rows >= 12);  // the smooth domains do resolve: the check is not vacuous
}

TEST_CASE("quadrature error: train --pw-rule adaptive records its pieces, and needs --pw-tolerance") {
  const auto r = test::RunRdfl(
      "train --domain navigation --method rdf --pw-rule adaptive --pw-tolerance 1e-3 --restarts 1 "
      "--iterations 3 --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& q = j.at("training_quadrature");
  CHECK(q.at("rule") == "adaptive");
  CHECK(q.at("estimated_rel_error_value").get<double>() <= 1e-3);
  CHECK(q.at("estimated_rel_error_gradient").get<double>() <= 1e-3);
  const auto& pieces = q.at("pieces");
  REQUIRE(pieces.size() == 1);
  CHECK(pieces.at(0).front() == 0.2);
  CHECK(pieces.at(0).back() == 1.0);
  CHECK(q.at("nodes").get<int>() == 15 * (static_cast<int>(pieces.at(0).size()) - 1));
  CHECK(q.at("solves").get<int>() >= q.at("nodes").get<int>());
  const std::string t = "train --domain navigation --iterations 1 --restarts 1 --method rdf ";
  test::CheckOneLineInputError(test::RunRdfl(t + "--pw-rule adaptive"),
                               "--pw-rule adaptive: needs --pw-tolerance");
  test::CheckOneLineInputError(
      test::RunRdfl(t + "--pw-rule adaptive --pw points:0.3,0.7 --pw-tolerance 1e-3"),
      "--pw-rule adaptive: places nodes on uniform:, beta: and normal:");
  test::CheckOneLineInputError(
      test::RunRdfl(t + "--pw-rule adaptive --pw 'uniform:0.2:1;exclude=train' --pw-tolerance 1e-3"),
      "--pw-rule adaptive: cannot take a ;exclude= modifier");
}

TEST_CASE("quadrature error: rdfl quadrature's adaptive rows meet their tolerance against the reference" *
          doctest::test_suite("statistical")) {
  const auto r = test::RunRdfl(
      "quadrature --domain cancer --rules adaptive,gauss --points 3 --tolerances 1e-2,1e-4 --json");
  REQUIRE(r.status == 0);
  const auto rows = nlohmann::json::parse(r.out).at("rows");
  REQUIRE(rows.size() == 3);
  for (int i = 0; i < 2; ++i) {
    const auto& row = rows[i];
    CHECK(row.at("rule") == "adaptive");
    const double tolerance = row.at("tolerance").get<double>();
    CHECK(row.at("estimated_rel_error_value").get<double>() <= tolerance);
    CHECK(row.at("rel_error_value").get<double>() <= 2.0 * tolerance);
    CHECK(row.at("rel_error_gradient").get<double>() <= 2.0 * tolerance);
    CHECK(row.at("nodes").get<int>() == 15 * row.at("pieces").get<int>());
    CHECK(row.at("estimate_solves").get<int>() >= row.at("nodes").get<int>());
  }
  CHECK(rows[1].at("nodes").get<int>() >= rows[0].at("nodes").get<int>());
  CHECK(rows[2].at("rule") == "gauss");
  test::CheckOneLineInputError(test::RunRdfl("quadrature --domain toy --rules adaptive --tolerances 0"),
                               "--tolerances");
  test::CheckOneLineInputError(test::RunRdfl("quadrature --domain toy --rules adaptive --tolerances 1,x"),
                               "--tolerances");
}

TEST_CASE("quadrature error: rdfl bench --json reports the RDF nodes' rule, estimate and reference error" *
          doctest::test_suite("end_to_end")) {
  const auto r =
      test::RunRdfl("bench --domain cancer --pw-rule adaptive --pw-tolerance 1e-3 --pw-reference 16 --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& q = j.at("quadrature");
  CHECK(q.at("rule") == "adaptive");
  CHECK(q.at("tolerance") == 1e-3);
  CHECK(q.at("nodes") == j.at("pw_points"));
  CHECK(q.at("nodes").get<int>() == 15 * q.at("points").get<int>());
  CHECK(q.at("estimated_rel_error_value").get<double>() <= 1e-3);
  CHECK(q.at("estimated_rel_error_gradient").get<double>() <= 1e-3);
  CHECK(q.at("estimate_solves").get<int>() >= q.at("nodes").get<int>());
  CHECK(q.at("reference").at("pieces") == 16);
  CHECK(q.at("reference").at("rel_error_value").get<double>() <= 2e-3);
  CHECK(q.at("reference").at("rel_error_gradient").get<double>() <= 2e-3);
  CHECK(j.at("rdf_over_df").get<double>() > 0.0);
  // The per-preference cost is (RDF − DF) spread over the preferences beyond DF's one.
  const int extra =
      j.at("rdf").at("preferences_solved").get<int>() - j.at("df").at("preferences_solved").get<int>();
  REQUIRE(extra > 0);
  CHECK(j.at("per_preference_seconds").get<double>() ==
        doctest::Approx((j.at("rdf_seconds").get<double>() - j.at("df_seconds").get<double>()) / extra));
  CHECK(j.at("per_preference_over_df").get<double>() ==
        doctest::Approx(j.at("per_preference_seconds").get<double>() / j.at("df_seconds").get<double>()));
  // No preference beyond DF's (P(w) is the point w_train): no per-preference cost, not a
  // negative one.
  const auto single = nlohmann::json::parse(
      test::RunRdfl("bench --domain cancer --pw points:0.75 --w-train 0.75 --json").out);
  CHECK(single.at("rdf").at("preferences_solved") == 1);
  CHECK(single.at("per_preference_seconds").is_null());
  CHECK(single.at("per_preference_over_df").is_null());
  CHECK(test::RunRdfl("bench --domain cancer --pw points:0.75 --w-train 0.75")
            .out.find("per extra preference: none") != std::string::npos);
  // Fixed rules: the estimate only on request (it costs two more rules' solves).
  for (const char* rule : {"gauss", "trapezoid", "clenshaw-curtis", "mean", "adaptive"}) {
    const std::string base = Cat("bench --domain cancer --pw-points 3 --pw-rule ", rule, " --json");
    const auto plain = nlohmann::json::parse(test::RunRdfl(base).out).at("quadrature");
    INFO(rule);
    CHECK(plain.at("rule") == rule);
    CHECK(plain.at("estimated_rel_error_value").is_null());
    CHECK(!plain.contains("reference"));
    const auto estimated = nlohmann::json::parse(test::RunRdfl(base + " --pw-estimate").out).at("quadrature");
    CHECK(!estimated.at("estimated_rel_error_value").is_null());
    CHECK(estimated.at("estimate_solves").get<int>() > 0);
  }
  const auto fixed = nlohmann::json::parse(
      test::RunRdfl("bench --domain cancer --pw points:0.6,0.9 --pw-estimate --json").out);
  CHECK(fixed.at("quadrature").at("estimated_rel_error_value").is_null());
  const std::string b = "bench --domain cancer ";
  test::CheckOneLineInputError(test::RunRdfl(b + "--pw-reference 0"), "--pw-reference");
  test::CheckOneLineInputError(test::RunRdfl(b + "--pw-tolerance 2"), "--pw-tolerance");
  test::CheckOneLineInputError(test::RunRdfl(b + "--pw points:0.6 --pw-tolerance 1e-3"),
                               "--pw-tolerance: P(w) 'points:0.6' has fixed nodes");
  test::CheckOneLineInputError(test::RunRdfl(b + "--pw points:0.6 --pw-reference 4"), "--pw-reference");
  test::CheckOneLineInputError(test::RunRdfl("bench --domain linear-lqr --pw-tolerance 1e-3"),
                               "--pw-tolerance");
}

TEST_CASE("quadrature error: the adaptive rule stops at its piece budget with the estimate it reached" *
          doctest::test_suite("statistical")) {
  RegisterBuiltinDomains();
  auto domain = DomainRegistry::Global().Create("toy");
  const Preference wt = ParsePreference(domain->defaults().w_train, 2, "w_train");
  PwOptions pw;
  pw.spec = "uniform:0.5:1";
  pw.rule = QuadratureRule::kAdaptive;
  const std::string message = test::MessageOf<NumericalError>(
      [&] { ChooseAdaptiveQuadrature(*domain, pw, 1e-14, wt, domain->model().default_theta(), {}); });
  CHECK(message.find("--pw-tolerance 1e-14: the adaptive rule's estimated error with 64 pieces is still") !=
        std::string::npos);
  CHECK(message.find("loosen the tolerance or choose another --pw-rule") != std::string::npos);
  for (double bad : {0.0, 1.0, std::nan("")})
    CHECK(test::MessageOf<InputError>([&] {
            ChooseAdaptiveQuadrature(*domain, pw, bad, wt, domain->model().default_theta(), {});
          }).find("--pw-tolerance: must be in (0, 1)") != std::string::npos);
}
