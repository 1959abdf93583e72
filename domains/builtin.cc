#include "domains/builtin.h"

#include "core/registry.h"
#include "core/rng.h"
#include "domains/cancer/cancer_domain.h"
#include "domains/cancer_lqr/cancer_lqr_domain.h"
#include "domains/chain/chain_domain.h"
#include "domains/deep_sea_treasure/deep_sea_treasure_domain.h"
#include "domains/file/file_domain.h"
#include "domains/four_room/four_room_domain.h"
#include "domains/fruit_tree/fruit_tree_domain.h"
#include "domains/linear_lqr/linear_lqr_domain.h"
#include "domains/mountain_car/mountain_car_domain.h"
#include "domains/navigation/navigation_domain.h"
#include "domains/point_mass/point_mass_domain.h"
#include "domains/resource_gathering/resource_gathering_domain.h"
#include "domains/toy/toy_domain.h"

namespace rdfl {

// Every option range below is what test/domains/domain_options_test.cc builds and
// gradient-checks at both ends and inside; widen one only with that test.
void RegisterBuiltinDomains() {
  auto& registry = DomainRegistry::Global();
  if (!registry.Contains("cancer"))
    registry.Register(
        "cancer",
        "the paper's cancer simulator (§5.2, Ribba/Yauney-Shah), one patient per seed, linear MTD "
        "model on a (t, MTD, C) grid; options mtd_nodes, conc_nodes, sigma, rollouts, mle_episodes",
        [](const DomainConfig& config) {
          CancerOptions o;
          o.mtd_nodes = config.GetInt("mtd_nodes", o.mtd_nodes, 4, 60);
          o.conc_nodes = config.GetInt("conc_nodes", o.conc_nodes, 2, 20);
          o.sigma = config.GetDouble("sigma", o.sigma, 0.0, 0.5);
          o.rollouts = config.GetInt("rollouts", o.rollouts, 1, 100000);
          o.mle_episodes = config.GetInt("mle_episodes", o.mle_episodes, 1, 100000);
          return std::make_unique<CancerDomain>(config.seed, o);
        });
  if (!registry.Contains("cancer-lqr"))
    registry.RegisterLqr(
        "cancer-lqr",
        "the paper's cancer setting planned by soft LQR (§4): linear model of the Ribba/Yauney-Shah "
        "compartments, horizon 30, deployed in the nonlinear simulator; options sigma, control_cost, "
        "tau, train_rollouts, eval_rollouts, mle_episodes",
        [](const DomainConfig& config) {
          CancerLqrOptions o;
          o.sigma = config.GetDouble("sigma", o.sigma, 0.0, 0.2);
          o.control_cost = config.GetDouble("control_cost", o.control_cost, 0.1, 1000.0);
          o.tau = config.GetDouble("tau", o.tau, 1e-3, 100.0);
          o.train_rollouts = config.GetInt("train_rollouts", o.train_rollouts, 2, 100000);
          o.eval_rollouts = config.GetInt("eval_rollouts", o.eval_rollouts, 2, 100000);
          o.mle_episodes = config.GetInt("mle_episodes", o.mle_episodes, 1, 100000);
          return std::make_unique<CancerLqrDomain>(config.seed, o);
        });
  if (!registry.Contains("linear-lqr"))
    registry.RegisterLqr(
        "linear-lqr",
        "2-state linear-Gaussian truth planned by soft LQR, 3 parameters (test domain: "
        "adjoint gradients, exact returns, True)",
        [](const DomainConfig& config) { return std::make_unique<LinearLqrDomain>(config.seed); });
  if (!registry.Contains("point-mass"))
    registry.RegisterLqr(
        "point-mass",
        "a puck with quadratic drag reaching target A or B, planned by soft LQR with a 3-parameter "
        "linear model (docs/domains/point-mass.md); options quadratic_drag, velocity_noise, horizon, tau, "
        "rollouts, eval_rollouts, mle_episodes",
        [](const DomainConfig& config) {
          PointMassDomainOptions o;
          PointMassOptions& p = o.physics;
          p.quadratic_drag = config.GetDouble("quadratic_drag", p.quadratic_drag, 0.0, 100.0);
          p.velocity_noise = config.GetDouble("velocity_noise", p.velocity_noise, 0.0, 1.0);
          p.horizon = config.GetInt("horizon", p.horizon, 1, PointMassOptions::kMaxHorizon);
          p.tau = config.GetDouble("tau", p.tau, 1e-6, 100.0);
          p.rollouts = config.GetInt("rollouts", p.rollouts, 2, 100000);
          p.seed = DeriveSeed(config.seed, 0xc12);
          o.eval_rollouts = config.GetInt("eval_rollouts", o.eval_rollouts, 2, 100000);
          o.mle_episodes = config.GetInt("mle_episodes", o.mle_episodes, 1, 100000);
          return std::make_unique<PointMassDomain>(config.seed, o);
        });
  if (!registry.Contains("toy"))
    registry.Register("toy",
                      "the paper's synthetic toy (§5.1): s' = s + c·a against θ* = (1.5, 5); "
                      "options spacing (0.5), bases (2; 3 adds r2 = -1 per step)",
                      [](const DomainConfig& config) {
                        ToyOptions o;
                        // Coarser than 2 the grid cannot carry the period-5 square wave (the gradient
                        // vanishes); finer than 0.25 one gradient takes seconds.
                        o.spacing = config.GetDouble("spacing", o.spacing, 0.25, 2.0);
                        o.mle_samples = config.GetInt("mle_samples", o.mle_samples, 1, 100000000);
                        o.bases = config.GetInt("bases", o.bases, 2, 3);  // 3: + r2 = -1 per step
                        return std::make_unique<ToyDomain>(o);
                      });
  if (!registry.Contains("mountain-car"))
    registry.Register(
        "mountain-car",
        "the paper's multi-objective Mountain Car (§5.3): 15x15 tabular model, 81x81 true grid; "
        "options model (tabular, physics, tied), model_nodes, true_nodes, gamma, mle_samples, eval_starts, "
        "prior",
        [](const DomainConfig& config) {
          MountainCarOptions o;
          o.seed = config.seed;
          o.model_nodes = config.GetInt("model_nodes", o.model_nodes, 3, 31);  // 9 logits/row
          o.true_nodes = config.GetInt("true_nodes", o.true_nodes, 3, 161);
          o.gamma = config.GetDouble("gamma", o.gamma, 0.5, 0.9999);
          o.mle_samples = config.GetInt("mle_samples", o.mle_samples, 1, 100000000);
          o.eval_starts = config.GetInt("eval_starts", o.eval_starts, 1, 100000);
          o.prior = config.GetString("prior", o.prior, {"physics", "uniform"});
          o.model = config.GetString("model", o.model, {"tabular", "physics", "tied"});
          return std::make_unique<MountainCarDomain>(o);
        });
  if (!registry.Contains("navigation"))
    registry.Register(
        "navigation",
        "N x N stochastic grid world with a river and a vortex the 4-parameter model cannot hold "
        "(benchmark domain, 4*N^2 state-action pairs); options size (12), gamma (0.95), tau (0.2)",
        [](const DomainConfig& config) {
          NavigationOptions o;
          o.size = config.GetInt("size", o.size, 2, 1000);          // if it fits in memory
          o.gamma = config.GetDouble("gamma", o.gamma, 0.8, 0.99);  // 0.999 fails Taylor
          o.tau = config.GetDouble("tau", o.tau, 0.01, 10.0);
          return std::make_unique<NavigationDomain>(o);
        });
  if (!registry.Contains("deep-sea-treasure"))
    registry.Register(
        "deep-sea-treasure",
        "Vamplew et al. 2011's deep sea treasure (treasure 1..124 vs -1 per move), a 4-parameter "
        "slip model; seed > 0 adds a current that grows with depth (docs/domains/deep-sea-treasure.md); "
        "options gamma (0.99; 1 = undiscounted), tau (0.1)",
        [](const DomainConfig& config) {
          DeepSeaTreasureOptions o;
          o.gamma = config.GetDouble("gamma", o.gamma, 0.5, 1.0);
          o.tau = config.GetDouble("tau", o.tau, 0.01, 1.0);
          return std::make_unique<DeepSeaTreasureDomain>(config.seed, o);
        });
  if (!registry.Contains("four-room"))
    registry.Register("four-room",
                      "Sutton et al. 1999's four rooms, stochastic moves and a wind in the right rooms, two "
                      "goals (K = 2), a 4-parameter slip model without wind; the true dynamics are drawn per "
                      "seed (docs/domains/four-room.md); options gamma (0.95), tau (0.01)",
                      [](const DomainConfig& config) {
                        FourRoomOptions o;
                        o.gamma = config.GetDouble("gamma", o.gamma, 0.8, 0.99);
                        o.tau = config.GetDouble("tau", o.tau, 0.005, 1.0);
                        return std::make_unique<FourRoomDomain>(config.seed, o);
                      });
  if (!registry.Contains("resource-gathering"))
    registry.Register(
        "resource-gathering",
        "Barrett & Narayanan 2008's resource gathering as MO-Gymnasium defines it (K = 3: killed, "
        "gold, gem), a 4-parameter slip model; seed > 0 draws the enemies' attack probabilities "
        "(docs/domains/resource-gathering.md); options gamma "
        "(0.96), tau (0.01)",
        [](const DomainConfig& config) {
          ResourceGatheringOptions o;
          o.gamma = config.GetDouble("gamma", o.gamma, 0.5, 1.0);
          o.tau = config.GetDouble("tau", o.tau, 0.01, 1.0);
          return std::make_unique<ResourceGatheringDomain>(config.seed, o);
        });
  if (!registry.Contains("fruit-tree"))
    registry.Register(
        "fruit-tree",
        "Yang et al. 2019's fruit tree as MO-Gymnasium defines it (K = 6 nutrients at the leaves of a "
        "binary tree), a 2-parameter slip model; seed > 0 draws a fall probability per fork "
        "(docs/domains/fruit-tree.md); options depth (6: 5..7), "
        "gamma (1), tau (0.1)",
        [](const DomainConfig& config) {
          FruitTreeOptions o;
          o.depth = config.GetInt("depth", o.depth, 5, 7);
          o.gamma = config.GetDouble("gamma", o.gamma, 0.5, 1.0);
          o.tau = config.GetDouble("tau", o.tau, 0.01, 1.0);
          return std::make_unique<FruitTreeDomain>(config.seed, o);
        });
  if (!registry.Contains("file"))
    registry.Register(
        "file",
        "an MDP from Matrix Market files (docs/writing-a-domain.md): P_true, kernels K_j, rewards, d0; "
        "model P = sum_j softmax(theta)_j K_j; option dir (default: a built-in 3-state example)",
        [](const DomainConfig& config) {
          return std::make_unique<FileDomain>(config.GetText("dir", "directory with problem.json and *.mtx"));
        });
  if (!registry.Contains("slippery-ring"))
    registry.Register("slippery-ring", "8-state stochastic ring, 33 logit parameters (test domain, γ = 0.95)",
                      [](const DomainConfig&) { return std::make_unique<SlipperyRingDomain>(); });
  if (!registry.Contains("aggregated-ring"))
    registry.Register("aggregated-ring",
                      "the slippery ring planned with a 4-state model read through a Q lift (test domain)",
                      [](const DomainConfig&) { return std::make_unique<AggregatedRingDomain>(); });
}

}  // namespace rdfl
