add_library(apibrm_core
  error.cc
  text.cc
  mdp/domain.cc
  mdp/tabular_mdp.cc
  domains/params.cc
  domains/registry.cc
  domains/chain_walk/chain_walk.cc
  domains/ode_integration.cc
  domains/inverted_pendulum/inverted_pendulum.cc
  domains/cart_pole/cart_pole.cc
  domains/car_on_hill/car_on_hill.cc
  domains/bicycle/bicycle.cc
  kernels/state_action_rbf.cc
  kernels/kernel_matrix.cc
  kernels/bellman_kernel.cc
  kernels/feature_kernel.cc
  kernels/sample_stores.cc
  svr/problem.cc
  svr/kkt.cc
  svr/smo.cc
  svr/libsvm_format.cc
  svr/incremental.cc
  rl/q_function.cc
  rl/policy.cc
  rl/sampling.cc
  rl/bellman_samples.cc
  rl/api_brm.cc
  rl/online_api_brm.cc
  rl/evaluation.cc
  rl/tabulate.cc
)
add_library(apibrm::core ALIAS apibrm_core)
set_target_properties(apibrm_core PROPERTIES EXPORT_NAME core OUTPUT_NAME apibrm_core)
target_include_directories(apibrm_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/apibrm>)
target_link_libraries(apibrm_core PUBLIC Eigen3::Eigen PRIVATE apibrm_warnings)
target_compile_features(apibrm_core PUBLIC cxx_std_20)
