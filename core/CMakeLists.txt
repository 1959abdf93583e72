add_library(rdfl_core
  adam.cc affine_linear_gaussian_model.cc linear_gaussian.cc linear_gaussian_model.cc domain.cc domain_defaults.cc
  policy_kind.cc
  lqr_domain.cc memory_budget.cc model_class.cc model_validation.cc parse.cc plugin_attribution.cc
  plugin_attribution_lqr.cc
  plugin_loader.cc preference.cc problem.cc pw_spec.cc quadrature_rules.cc q_lift.cc registry.cc domain_config.cc
  regular_file.cc
  soft_bellman.cc transition_values.cc transition_writer.cc transitions.cc vjp_check.cc)
target_include_directories(rdfl_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/rdfl>)
target_include_directories(rdfl_core SYSTEM PUBLIC $<BUILD_INTERFACE:${CERES_JET_INCLUDE_DIR}>)
target_link_libraries(rdfl_core PUBLIC Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS})  # dl: plugin_loader.cc
