find_package(GTest REQUIRED)
include(GoogleTest)

# LIBSVM (Debian libsvm-dev) is the peer the batch solver is checked against.
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)
add_library(apibrm_libsvm_peer STATIC support/libsvm_peer.cc)
target_include_directories(apibrm_libsvm_peer PUBLIC ${LIBSVM_INCLUDE_DIR})
target_link_libraries(apibrm_libsvm_peer PUBLIC apibrm::core ${LIBSVM_LIBRARY} PRIVATE apibrm_warnings)

function(apibrm_test name source label)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE apibrm::experiments apibrm_libsvm_peer GTest::gtest_main apibrm_warnings)
  target_compile_definitions(${name} PRIVATE APIBRM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

apibrm_test(tabular_mdp_test core/mdp/tabular_mdp_test.cc unit)
apibrm_test(chain_walk_test core/domains/chain_walk_test.cc unit)
apibrm_test(continuous_domains_test core/domains/continuous_domains_test.cc unit)
apibrm_test(domain_spec_test core/domains/domain_spec_test.cc unit)
apibrm_test(bellman_kernel_test core/kernels/bellman_kernel_test.cc unit)
apibrm_test(smo_test core/svr/smo_test.cc unit)
apibrm_test(libsvm_agreement_test core/svr/libsvm_agreement_test.cc integration)
apibrm_test(libsvm_format_test core/svr/libsvm_format_test.cc unit)
apibrm_test(incremental_test core/svr/incremental_test.cc unit)
apibrm_test(api_brm_test core/rl/api_brm_test.cc integration)
apibrm_test(online_api_brm_test core/rl/online_api_brm_test.cc integration)
apibrm_test(evaluation_test core/rl/evaluation_test.cc unit)
apibrm_test(q_function_test core/rl/q_function_test.cc unit)
apibrm_test(sampling_test core/rl/sampling_test.cc unit)
apibrm_test(config_test config/config_test.cc unit)
apibrm_test(continuous_outputs_test experiments/continuous_outputs_test.cc unit)
apibrm_test(mixing_test theory_checks/mixing_test.cc unit)
apibrm_test(bellman_residual_test theory_checks/bellman_residual_test.cc unit)
apibrm_test(concentrability_test theory_checks/concentrability_test.cc unit)
apibrm_test(concentrability_histogram_test theory_checks/concentrability_histogram_test.cc unit)
apibrm_test(capacity_test theory_checks/capacity_test.cc unit)
apibrm_test(bounds_test theory_checks/bounds_test.cc unit)
apibrm_test(grid_value_iteration_test theory_checks/grid_value_iteration_test.cc unit)

add_test(NAME cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/cli_test.sh $<TARGET_FILE:apibrm> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_test PROPERTIES LABELS integration)

# Smoke version of the seed study (docs/RESULTS.md §1): 3 seeds, both formulations.
add_test(NAME chain_walk_seeds_smoke
  COMMAND python3 ${PROJECT_SOURCE_DIR}/experiments/scripts/chain_walk_seeds.py --bin $<TARGET_FILE:apibrm> --seeds 1-3
          --out ${CMAKE_CURRENT_BINARY_DIR}/chain_walk_seeds_smoke)
set_tests_properties(chain_walk_seeds_smoke PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "\\| merged_sa \\| [0-9]+/3 \\| 3/3 \\|")

# Smoke versions of every §5.6–5.9 config (tests/experiments/smoke_run.sh lists the overrides).
file(GLOB apibrm_continuous_configs ${PROJECT_SOURCE_DIR}/experiments/configs/*.toml)
foreach(config ${apibrm_continuous_configs})
  get_filename_component(name ${config} NAME_WE)
  if(name MATCHES "^chain_walk")
    continue()
  endif()
  add_test(NAME smoke_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/smoke_run.sh $<TARGET_FILE:apibrm> ${config}
            ${CMAKE_CURRENT_BINARY_DIR}/smoke/${name})
  set_tests_properties(smoke_${name} PROPERTIES LABELS smoke)
endforeach()

# Behaviour lock of the architecture refactoring: the same output files as recorded before it.
add_test(NAME golden_outputs
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/golden/golden.py --bin $<TARGET_FILE:apibrm> --src ${PROJECT_SOURCE_DIR}
          --work ${CMAKE_CURRENT_BINARY_DIR}/golden --compare ${PROJECT_SOURCE_DIR}/tests/golden/expected.txt)
set_tests_properties(golden_outputs PROPERTIES LABELS integration)

# No function in app/ or experiments/ longer than 80 lines.
add_test(NAME function_length COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/function_length.py --max 80 app experiments
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(function_length PROPERTIES LABELS unit)
