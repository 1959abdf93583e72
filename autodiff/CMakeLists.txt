add_library(rdfl_autodiff finite_difference.cc lqr_gradient.cc implicit_gradient.cc model_vjp.cc seeding.cc
  unrolled_gradient.cc)
target_link_libraries(rdfl_autodiff PUBLIC rdfl_core rdfl_solvers)
