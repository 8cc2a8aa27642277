add_library(apibrm_experiments STATIC
  config.cc
  run_folder.cc
  common.cc
  offline_experiment.cc
  online_experiment.cc
  domain_defaults.cc
  continuous_outputs.cc
  progress.cc
  svr_command.cc
  simulate_command.cc
  check_common.cc
  check_mixing.cc
  check_bound.cc
  check_rate.cc
  check_capacity.cc
  check_concentrability.cc
  check_claims.cc
  check_command.cc)
add_library(apibrm::experiments ALIAS apibrm_experiments)
target_link_libraries(apibrm_experiments
  PUBLIC apibrm::core apibrm::theory nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
  PRIVATE apibrm_warnings)
target_compile_definitions(apibrm_experiments PRIVATE APIBRM_VERSION="${PROJECT_VERSION}")

add_executable(apibrm main.cc)
target_link_libraries(apibrm PRIVATE apibrm::experiments apibrm_warnings)
