#include "experiments/method/gradcheck_report_json.h"

#include <cmath>
#include <limits>

#include "experiments/io/json_io.h"
#include "experiments/io/version.h"
#include "experiments/method/result_json.h"

namespace rdfl {

namespace {

nlohmann::json TaylorJson(const TaylorTest& t) {
  return {{"passed", t.passed},
          {"conclusive", t.conclusive},
          {"verdict", t.verdict},
          {"steps", t.steps},
          {"remainders", t.remainders}};
}

}  // namespace

nlohmann::json ToJson(const GradientCheckReport& r) {
  nlohmann::json components = nlohmann::json::array();
  for (const auto& c : r.components)
    components.push_back({{"index", c.index},
                          {"ift", c.ift},
                          {"fd", c.fd},
                          {"unrolled", c.unrolled},
                          {"abs_error", c.abs_error},
                          {"rel_error", c.rel_error},
                          {"fd_error", c.fd_error},
                          {"tolerance", c.tolerance},
                          {"fd_step", c.fd_step},
                          {"fd_evaluations", c.fd_evaluations},
                          {"passed", c.passed},
                          {"inconclusive", c.inconclusive},
                          {"kink", c.kink},
                          {"forward", c.forward},
                          {"backward", c.backward},
                          {"kink_side", c.side}});
  const GradientCheckOptions& o = r.options;
  nlohmann::json fd_step = o.fd_step > 0.0 ? nlohmann::json(o.fd_step) : nlohmann::json("auto");
  return {
      {"schema", kGradcheckJsonSchema},
      {"family", "tabular"},
      // how the IFT gradient's ∂P/∂θ part was taken: the model's VJP, or ⌈p/8⌉ Jet passes
      {"ift_route", r.vjp_route ? "vjp" : "jet_passes"},
      {"ok", r.ok},
      {"theta", ToJson(r.theta)},
      {"value", r.value},
      {"value_noise", r.value_noise},
      {"settings",
       {{"rtol", o.rtol},
        {"atol", o.atol},
        {"fd_step", fd_step},
        {"fd_safety", o.fd_safety},
        {"unroll_tolerance", o.unroll_tolerance},
        {"identity_tolerance", o.identity_tolerance},
        {"vjp_tolerance", o.vjp_tolerance},
        {"max_full_params", o.max_full_params},
        {"directions", o.directions}}},
      {"fd_passed", r.fd_passed},
      {"worst", r.worst},
      // inf when every finite difference is exactly 0 (nothing to resolve against)
      {"resolution", std::isfinite(r.resolution) ? nlohmann::json(r.resolution) : nlohmann::json(nullptr)},
      {"components", components},
      {"max_rel_error", r.rel_error_fd},
      {"max_rel_error_unrolled", r.rel_error_unrolled},
      {"identity_residual", r.identity_residual},
      // a model class with a vector-Jacobian product: its IFT gradient vs the Jet route's (null: no VJP)
      {"max_rel_error_vjp_jets",
       r.vjp_route ? nlohmann::json(r.rel_error_vjp_jets) : nlohmann::json(nullptr)},
      {"directional", r.directional},
      {"gradient_ift", ToJson(r.ift)},
      {"gradient_unrolled", ToJson(r.unrolled)},
      {"gradient_fd", ToJson(r.fd)},
      {"taylor", TaylorJson(r.taylor)},
      {"health", ToJson(r.health)},
      {"failures", r.log},
      {"warnings", r.warnings}};
}

nlohmann::json ToJson(const LqrGradientCheckReport& r, const LqrGradientCheckOptions& o) {
  const nlohmann::json null;
  const Eigen::VectorXd& exact = r.has_adjoint ? r.adjoint : r.jets;
  Eigen::Index worst = 0;
  if (exact.size() > 0) (exact - r.fd).cwiseAbs().maxCoeff(&worst);
  const double fd_step = std::cbrt(std::numeric_limits<double>::epsilon());  // CentralDifferences' H
  return {{"schema", kGradcheckJsonSchema},
          {"family", "lqr"},
          // the adjoint (reverse Riccati sweep / DARE IFT) needs a linear truth; with a simulator
          // the exact gradient is forward Jets, and then it is also the "unrolled" one
          {"ift_route", r.has_adjoint ? "adjoint" : "forward_jets"},
          {"ok", r.ok},
          {"theta", ToJson(r.theta)},
          {"value", r.value},
          {"value_noise", null},
          {"settings",
           {{"rtol", o.rtol_fd},
            {"atol", null},
            {"fd_step", fd_step},
            {"fd_safety", null},
            {"unroll_tolerance", o.rtol_modes},
            {"identity_tolerance", null},
            {"vjp_tolerance", null},
            {"max_full_params", null},
            {"directions", null}}},
          {"fd_passed", r.rel_error_fd <= o.rtol_fd},
          {"worst", static_cast<int>(worst)},
          // the normwise comparison catches an error above rtol·max(‖exact‖∞, ‖fd‖∞)
          {"resolution", o.rtol_fd},
          {"components", null},
          {"max_rel_error", r.rel_error_fd},
          {"max_rel_error_unrolled", r.has_adjoint ? nlohmann::json(r.rel_error_modes) : null},
          {"identity_residual", null},
          {"max_rel_error_vjp_jets", null},
          {"directional", false},
          {"gradient_ift", ToJson(exact)},
          {"gradient_unrolled", ToJson(r.jets)},
          {"gradient_fd", ToJson(r.fd)},
          {"taylor", TaylorJson(r.taylor)},
          {"health", ToJson(r.health)},
          {"failures", r.log},
          {"warnings", nlohmann::json::array()}};
}

}  // namespace rdfl
