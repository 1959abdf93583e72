add_library(rdfl_solvers backward_induction.cc deterministic_planner.cc exact_front.cc linear_support.cc
  pareto_front.cc gmres.cc ilu0.cc planner.cc policy_evaluation.cc sparse_lu.cc
  state_system.cc system_solver.cc condition_estimate.cc lockstep_systems.cc lockstep_ilu0.cc lockstep_gmres.cc
  linear_gaussian_return.cc monte_carlo_return.cc soft_lqr.cc stein_equation.cc)
target_link_libraries(rdfl_solvers PUBLIC rdfl_core PRIVATE rdfl_suitesparse)
