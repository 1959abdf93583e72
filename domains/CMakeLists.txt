add_library(rdfl_domains builtin.cc cancer/cancer_domain.cc cancer/cancer_simulator.cc cancer_lqr/cancer_lqr_domain.cc linear_lqr/linear_lqr_domain.cc common/mle.cc common/lqr_mle.cc common/defaults_for_bases.cc chain/chain_domain.cc file/file_domain.cc file/matrix_market.cc mountain_car/mountain_car_domain.cc mountain_car/mountain_car_physics_model.cc mountain_car/mountain_car_tied_model.cc navigation/navigation_domain.cc toy/toy_domain.cc
  point_mass/point_mass_domain.cc point_mass/point_mass_model.cc point_mass/point_mass_simulator.cc
  point_mass/point_mass_task.cc)
target_link_libraries(rdfl_domains PUBLIC rdfl_core rdfl_autodiff PRIVATE nlohmann_json::nlohmann_json)  # json: file/problem.json
