# The theory of Chapters 2-4 measured: estimators, bounds, reference solutions, their statistics.
add_library(apibrm_theory
  bellman_residual.cc
  mixing.cc
  mixing_symbols.cc
  stationarity.cc
  mixing_rate_test.cc
  mixing_calibration.cc
  mixing_tables.cc
  statistics.cc
  sequential_confirmation.cc
  check_columns.cc
  coverage.cc
  coverage_table.cc
  coverage_mixing.cc
  coverage_residual.cc
  coverage_concentrability.cc
  coverage_capacity.cc
  coverage_rate.cc
  concentrability.cc
  concentrability_histogram.cc
  concentrability_table.cc
  capacity.cc
  pivoted_cholesky.cc
  effective_dimension.cc
  fourier_kernel.cc
  capacity_grams.cc
  capacity_tables.cc
  bounds.cc
  bound_table.cc
  grid_value_iteration.cc
  lqr.cc
  reference_controllers.cc
  interpolant.cc
  slopes.cc
  finite_run.cc
  rate_sweep.cc
  rate_analysis.cc
  rate_tables.cc
  circle_truth.cc
  circle_grid.cc
  truth_tables.cc
  circle_rate.cc
  circle_floor.cc
  circle_bound.cc)
add_library(apibrm::theory ALIAS apibrm_theory)
set_target_properties(apibrm_theory PROPERTIES EXPORT_NAME theory OUTPUT_NAME apibrm_theory)
target_link_libraries(apibrm_theory PUBLIC apibrm::config PRIVATE apibrm_warnings)
