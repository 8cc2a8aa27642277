find_package(GTest REQUIRED)
include(GoogleTest)

# LIBSVM (Debian libsvm-dev) is the peer the batch solver is checked against.
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)
add_library(apibrm_libsvm_peer STATIC support/libsvm_peer.cc)
target_include_directories(apibrm_libsvm_peer PUBLIC ${LIBSVM_INCLUDE_DIR})
target_link_libraries(apibrm_libsvm_peer PUBLIC apibrm::core ${LIBSVM_LIBRARY} PRIVATE apibrm_warnings)
# The reference second-order SMO without shrinking that the batch solver's iteration counts are checked against.
add_library(apibrm_reference_smo STATIC support/reference_smo.cc)
target_include_directories(apibrm_reference_smo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(apibrm_reference_smo PUBLIC apibrm::core PRIVATE apibrm_warnings)

# One test file per unit, linked against its own layer only (core tests see apibrm::core alone).
function(apibrm_test name source label library)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library} apibrm_libsvm_peer apibrm_reference_smo GTest::gtest_main apibrm_warnings)
  target_compile_definitions(${name} PRIVATE APIBRM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# core/
foreach(t text_test table_test names_test parallel_test mdp/tabular_mdp_test domains/chain_walk_test domains/continuous_domains_test domains/domain_spec_test domains/circle_test
          trig_series_test kernels/periodic_kernel_test kernels/state_action_rbf_test kernels/fast_exp_test kernels/point_set_test kernels/bellman_kernel_test kernels/sample_stores_test kernels/nystrom_basis_test
          svr/problem_test svr/kkt_test svr/smo_test svr/libsvm_format_test svr/incremental_test svr/decomposition_test svr/primal_newton_test svr/eps_delta_loss_test
          svr/low_rank_primal_test svr/low_rank_svr_test
          rl/policy_test rl/bellman_samples_test rl/q_function_test rl/certified_greedy_test rl/sampling_test rl/evaluation_test rl/tabulate_test
          rl/baselines/linear_basis_test rl/baselines/extra_trees_test rl/baselines/fitted_q_test rl/baselines/online_baselines_test)
  get_filename_component(n ${t} NAME)
  apibrm_test(${n} core/${t}.cc unit apibrm::core)
endforeach()
apibrm_test(limits_test core/limits_test.cc unit apibrm::config)
apibrm_test(libsvm_agreement_test core/svr/libsvm_agreement_test.cc integration apibrm::core)
apibrm_test(api_brm_test core/rl/api_brm_test.cc integration apibrm::core)
apibrm_test(online_api_brm_test core/rl/online_api_brm_test.cc integration apibrm::core)
apibrm_test(online_checkpoint_test core/rl/online_checkpoint_test.cc integration apibrm::core)
# dlib (Debian libdlib-dev; its config links BLAS and LAPACK) is the peer LSPI is checked against.
find_package(dlib REQUIRED)
apibrm_test(lspi_test core/rl/baselines/lspi_test.cc unit apibrm::core)
target_link_libraries(lspi_test PRIVATE dlib::dlib)
apibrm_test(bellman_readings_test core/rl/bellman_readings_test.cc integration apibrm::core)  # 40 s: the pinned pendulum table
# config/
foreach(t config_test option_fields_test setup_test evaluation_settings_test baseline_options_test)
  apibrm_test(${t} config/${t}.cc unit apibrm::config)
endforeach()
# theory_checks/
foreach(t mixing_test mixing_symbols_test mixing_calibration_test bellman_residual_test concentrability_test concentrability_histogram_test
          capacity_test effective_dimension_test capacity_grams_test bounds_test grid_value_iteration_test interpolant_test slopes_test
          finite_run_test rate_sweep_test lqr_test reference_controllers_test coverage_test statistics_test sequential_confirmation_test seed_statistics_test
          circle_truth_test circle_solvers_test rate_analysis_test circle_floor_test circle_bound_test)
  apibrm_test(${t} theory_checks/${t}.cc unit apibrm::theory)
endforeach()
# claims/
apibrm_test(claims_test claims/claims_test.cc unit apibrm::claims)
apibrm_test(coverage_fast_test theory_checks/coverage_fast_test.cc integration apibrm::theory)  # about 25 s: 200 replications x 5 cases
# experiments/ and app/
apibrm_test(continuous_outputs_test experiments/continuous_outputs_test.cc unit apibrm::experiments)
apibrm_test(transitions_csv_test experiments/transitions_csv_test.cc unit apibrm::experiments)
apibrm_test(model_file_test experiments/model_file_test.cc unit apibrm::experiments)
apibrm_test(saved_q_test experiments/saved_q_test.cc integration apibrm::experiments)
apibrm_test(baseline_experiment_test experiments/baseline_experiment_test.cc integration apibrm::experiments)
apibrm_test(comparison_test experiments/comparison_test.cc integration apibrm::experiments)
apibrm_test(sweep_test experiments/sweep_test.cc unit apibrm::experiments)
apibrm_test(run_folder_test experiments/run_folder_test.cc unit apibrm::experiments)
apibrm_test(run_checkpoint_test experiments/run_checkpoint_test.cc unit apibrm::experiments)
apibrm_test(flags_test app/flags_test.cc unit apibrm_cli)
apibrm_test(command_table_test app/command_table_test.cc unit apibrm_cli)
apibrm_test(exit_codes_test app/exit_codes_test.cc unit apibrm_cli)
apibrm_test(check_commands_test app/check_commands_test.cc integration apibrm_cli)

# apibrm sweep end to end; under mpirun too when Boost.MPI was found.
add_test(NAME sweep_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/sweep_test.sh $<TARGET_FILE:apibrm> ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/sweep_cli_test)
set_tests_properties(sweep_cli_test PROPERTIES LABELS integration)
add_test(NAME checkpoint_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/checkpoint_test.sh $<TARGET_FILE:apibrm>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_cli_test)
set_tests_properties(checkpoint_cli_test PROPERTIES LABELS integration)
if(APIBRM_HAVE_MPI)
  add_test(NAME sweep_mpi_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/sweep_test.sh $<TARGET_FILE:apibrm> ${PROJECT_SOURCE_DIR}
           ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi_test mpi)
  set_tests_properties(sweep_mpi_test PROPERTIES LABELS integration)
endif()
# Durability (docs/REFERENCE.md, "Durability"): every file operation of a run, a checkpointed run and
# a sweep failed or killed (fault_test.py), and one check per known fault (durability_test.py).
# Labelled unit so that CI runs them under ASan + UBSan too.
# Under the sanitizers every process is slower: two random kills instead of five (every K stays).
set(fault_kills 5)
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
  set(fault_kills 2)
endif()
add_test(NAME fault_test COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/fault_test.py --bin $<TARGET_FILE:apibrm>
         --src ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/fault_test --kills ${fault_kills})
add_test(NAME durability_test COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/durability_test.py --bin $<TARGET_FILE:apibrm>
         --src ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/durability_test)
set_tests_properties(fault_test durability_test PROPERTIES LABELS unit TIMEOUT 900)
add_test(NAME cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/cli_test.sh $<TARGET_FILE:apibrm> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_test PROPERTIES LABELS integration)
# REFERENCE's limits and refused inputs, row by row: exit 2, one line naming it, nothing written.
add_test(NAME promises_test COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/promises_test.py --bin $<TARGET_FILE:apibrm>
         --src ${PROJECT_SOURCE_DIR})
set_tests_properties(promises_test PROPERTIES LABELS integration)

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

# README's performance table script, at toy sizes (one run a side): it runs, and its thread check holds.
add_test(NAME perf_table_smoke COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/perf_table.py --bin $<TARGET_FILE:apibrm>
         --src ${PROJECT_SOURCE_DIR} --repeat 1 --repeat-online 1 --svr-n 300 --online-steps 100 --tolerances 1e-2 --eval-steps 200)
set_tests_properties(perf_table_smoke PROPERTIES LABELS smoke)

# The primal-against-SMO table of REFERENCE.md (Δ − ε → 0): it runs and its gaps shrink monotonically.
add_test(NAME primal_delta_table COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/primal_delta_table.py --bin $<TARGET_FILE:apibrm>)
set_tests_properties(primal_delta_table PROPERTIES LABELS smoke)
# The low-rank agreement study, small: both set-ups' sweeps, the pendulum's confirmation and exact sweep.
set(lra_dir ${CMAKE_CURRENT_BINARY_DIR}/low_rank_agreement_smoke)
add_test(NAME low_rank_agreement_smoke COMMAND sh -c "rm -rf '${lra_dir}' && python3 '${PROJECT_SOURCE_DIR}/experiments/scripts/low_rank_agreement.py' --bin '$<TARGET_FILE:apibrm>' --smoke --work '${lra_dir}/work' --results '${lra_dir}/results'")
set_tests_properties(low_rank_agreement_smoke PROPERTIES LABELS smoke
                     PASS_REGULAR_EXPRESSION "\\| pendulum \\| exact solver \\| confirm \\(1\\) \\|.*\\| bicycle \\| rank 40: 40 \\| screen \\(1\\) \\|")

# The circle rate study, small: cells grow one n at a time, continue from their recorded tables, stop when done.
add_test(NAME circle_rate_study_smoke COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/circle_rate_study_test.py
         --bin $<TARGET_FILE:apibrm> --work ${CMAKE_CURRENT_BINARY_DIR}/circle_rate_study_smoke)
set_tests_properties(circle_rate_study_smoke PROPERTIES LABELS smoke)

# The coverage study, small: cells recorded, not run again, merged into one coverage.csv.
add_test(NAME coverage_study_smoke COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/coverage_study_test.py
         --bin $<TARGET_FILE:apibrm> --work ${CMAKE_CURRENT_BINARY_DIR}/coverage_study_smoke)
set_tests_properties(coverage_study_smoke PROPERTIES LABELS smoke)
add_test(NAME parameter_study_print COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/parameter_study_test.py --bin $<TARGET_FILE:apibrm>)
set_tests_properties(parameter_study_print PROPERTIES LABELS smoke)
add_test(NAME run_cost_smoke COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/run_cost_test.py --bin $<TARGET_FILE:apibrm>)
set_tests_properties(run_cost_smoke PROPERTIES LABELS smoke)
add_test(NAME replication_spread_smoke COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/replication_spread_test.py
         --bin $<TARGET_FILE:apibrm> --work ${CMAKE_CURRENT_BINARY_DIR}/replication_spread_smoke)
set_tests_properties(replication_spread_smoke PROPERTIES LABELS smoke)

# The solver study, small: the chain walk's 30 runs, the offline pendulum on 50 trials (every solver).
set(ss_dir ${CMAKE_CURRENT_BINARY_DIR}/solver_study_smoke)
add_test(NAME solver_study_smoke COMMAND sh -c "rm -rf '${ss_dir}' && python3 '${PROJECT_SOURCE_DIR}/experiments/scripts/solver_study.py' --bin '$<TARGET_FILE:apibrm>' --smoke --threads 1 --work '${ss_dir}/work' --results '${ss_dir}/results'")
set_tests_properties(solver_study_smoke PROPERTIES LABELS smoke
                     PASS_REGULAR_EXPRESSION "\\| chain_walk_8 \\| low_rank \\| 10 \\| loss: [0-9.e-]+ ± [0-9.e-]+ \\| same policy on 10 of 10 seeds \\|.*\\| lagoudakis_parr \\| primal \\| 2 \\|")

# No function in the library or the tool longer than 80 lines.
add_test(NAME layers COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/layers_test.py --src ${PROJECT_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS unit)
# requires/ensures in every header of core/ and theory_checks/ that declares a function.
add_test(NAME contracts COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/contracts_test.py --src ${PROJECT_SOURCE_DIR})
set_tests_properties(contracts PROPERTIES LABELS unit)
add_test(NAME function_length COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/function_length.py --max 80 core config theory_checks experiments claims app python
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(function_length PROPERTIES LABELS unit)
add_test(NAME function_length_gate COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/function_length_test.py)
set_tests_properties(function_length_gate PROPERTIES LABELS unit)

# docs/REFERENCE.md and README against the command, key and domain tables; the docs stand alone.
add_test(NAME reference_docs COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/reference_test.py --bin $<TARGET_FILE:apibrm>
         --src ${PROJECT_SOURCE_DIR})
# Every output column named once: in its table (core/table.h), nowhere else in the code.
add_test(NAME columns COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/columns_test.py --bin $<TARGET_FILE:apibrm>
         --src ${PROJECT_SOURCE_DIR})
add_test(NAME docs_stand_alone COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/docs_test.py --src ${PROJECT_SOURCE_DIR})
# docs/RESULTS.md's readings tables are the recorded readings matrix (regenerate: readings_tables.py --update).
add_test(NAME results_tables COMMAND python3 ${PROJECT_SOURCE_DIR}/experiments/scripts/readings_tables.py
         --results ${PROJECT_SOURCE_DIR}/docs/results/readings --check ${PROJECT_SOURCE_DIR}/docs/RESULTS.md)
add_test(NAME sweep_tables COMMAND python3 ${PROJECT_SOURCE_DIR}/experiments/scripts/sweep_tables.py
         --results ${PROJECT_SOURCE_DIR}/docs/results --check ${PROJECT_SOURCE_DIR}/docs/RESULTS.md)
add_test(NAME sweep_tables_cases COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/experiments/sweep_tables_test.py)
# RESULTS §8's tables are the recorded solver studies' (regenerate: solver_study.py / low_rank_agreement.py --update).
add_test(NAME solver_tables COMMAND python3 ${PROJECT_SOURCE_DIR}/experiments/scripts/solver_study.py
         --results ${PROJECT_SOURCE_DIR}/docs/results/solvers --check ${PROJECT_SOURCE_DIR}/docs/RESULTS.md)
add_test(NAME low_rank_agreement_tables COMMAND python3 ${PROJECT_SOURCE_DIR}/experiments/scripts/low_rank_agreement.py
         --results ${PROJECT_SOURCE_DIR}/docs/results/low_rank_agreement --check ${PROJECT_SOURCE_DIR}/docs/RESULTS.md)
# README's and REFERENCE's coverage tables are the recorded study's (regenerate: coverage_table.py, README "Coverage").
add_test(NAME coverage_tables COMMAND python3 ${PROJECT_SOURCE_DIR}/experiments/scripts/coverage_table.py
         ${PROJECT_SOURCE_DIR}/docs/results/coverage/coverage_seed4.csv --check ${PROJECT_SOURCE_DIR}/README.md)
add_test(NAME coverage_tables_detail COMMAND python3 ${PROJECT_SOURCE_DIR}/experiments/scripts/coverage_table.py
         ${PROJECT_SOURCE_DIR}/docs/results/coverage/coverage_seed4.csv --detail --check ${PROJECT_SOURCE_DIR}/docs/REFERENCE.md)
add_test(NAME coverage_tables_1000 COMMAND python3 ${PROJECT_SOURCE_DIR}/experiments/scripts/coverage_table.py
         ${PROJECT_SOURCE_DIR}/docs/results/coverage/coverage_seed3_reps1000.csv --detail --check ${PROJECT_SOURCE_DIR}/docs/REFERENCE.md)
set_tests_properties(reference_docs columns docs_stand_alone results_tables sweep_tables sweep_tables_cases solver_tables low_rank_agreement_tables
                     coverage_tables coverage_tables_detail coverage_tables_1000 PROPERTIES LABELS unit)

# apibrm figures --quick: every figure drawn, valid, traced to its runs (tests/paper_figures_test.py);
# with the Python that `apibrm figures` itself uses (the one with matplotlib, app/CMakeLists.txt).
add_test(NAME paper_figures_quick
  COMMAND ${APIBRM_PYTHON} ${PROJECT_SOURCE_DIR}/tests/paper_figures_test.py --bin $<TARGET_FILE:apibrm> --src ${PROJECT_SOURCE_DIR})
set_tests_properties(paper_figures_quick PROPERTIES LABELS smoke TIMEOUT 600)

# The Python module (python/): pytest over tests/python, one ctest per file, each Python call
# against the command line on the same input (APIBRM_BIN), the module from the build tree.
if(APIBRM_HAVE_PYTHON)
  foreach(unit domains learner solvers theory errors reference)
    add_test(NAME python_${unit}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${unit}.py)
    set_tests_properties(python_${unit} PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;APIBRM_BIN=$<TARGET_FILE:apibrm>;APIBRM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  # The examples and the overhead benchmark, small.
  set(_py_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  add_test(NAME python_example_ar1 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/ar1_mixing.py --n 20000)
  add_test(NAME python_example_pendulum COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/pendulum_offline.py
    --episodes 60 --out ${CMAKE_CURRENT_BINARY_DIR}/pendulum_q.png)
  add_test(NAME python_mixing_bench_smoke COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/python_mixing.py
    --bin $<TARGET_FILE:apibrm> --n 20000 --repeats 1 --bootstrap 20)
  set_tests_properties(python_example_ar1 python_example_pendulum python_mixing_bench_smoke PROPERTIES LABELS python ENVIRONMENT "${_py_env}")
  # DEVIATIONS T22's numbers: the binning deficit (its β(1) the coverage case's exact 0.385556) and
  # the interval diagnosis, small.
  add_test(NAME binning_deficit COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/experiments/scripts/binning_deficit.py)
  set_tests_properties(binning_deficit PROPERTIES LABELS python
    PASS_REGULAR_EXPRESSION "beta\\(1\\) = 0\\.385556.* 8  0\\.366766  0\\.01879.* 64  0\\.384739  0\\.00082  2\\.97")
  add_test(NAME mixing_interval_diagnosis_smoke COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/experiments/scripts/mixing_interval_diagnosis.py
    --module ${PROJECT_BINARY_DIR}/python --n 2000 --paths 3)
  set_tests_properties(mixing_interval_diagnosis_smoke PROPERTIES LABELS python PASS_REGULAR_EXPRESSION "\n  4  0\\.01996  ")
  # cmake --install puts the module where Debian's Python finds it under the prefix.
  set(_py_inst ${CMAKE_CURRENT_BINARY_DIR}/python_install)
  add_test(NAME python_install COMMAND sh -c "rm -rf '${_py_inst}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${_py_inst}' --component python >/dev/null && cd / && PYTHONPATH='${_py_inst}/${APIBRM_PYTHON_INSTALL_DIR}' '${Python3_EXECUTABLE}' -c 'import apibrm, sys; sys.exit(0 if apibrm.__file__.startswith(\"${_py_inst}\") else 1)'")
  set_tests_properties(python_install PROPERTIES LABELS python)
endif()

# The fuzz targets replaying their committed corpora (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
