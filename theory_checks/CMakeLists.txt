# The theory of Chapters 2-4 measured: estimators, bounds, reference solutions, the claims ledger.
add_library(apibrm_theory
  bellman_residual.cc
  mixing.cc
  mixing_calibration.cc
  coverage.cc
  coverage_mixing.cc
  coverage_residual.cc
  coverage_concentrability.cc
  coverage_capacity.cc
  coverage_rate.cc
  concentrability.cc
  concentrability_histogram.cc
  capacity.cc
  capacity_grams.cc
  bounds.cc
  grid_value_iteration.cc
  lqr.cc
  reference_controllers.cc
  interpolant.cc
  slopes.cc
  finite_run.cc
  rate_sweep.cc
  claims/ledger.cc
  claims/tuned.cc
  claims/recorded.cc
  claims/bellman_gram_spectra.cc
  claims/thm_2_1.cc
  claims/eq_3_26.cc
  claims/thm_3_2.cc
  claims/eq_3_39.cc
  claims/table_3_1.cc
  claims/incremental_batch.cc
  claims/thm_4_3.cc
  claims/thm_4_2.cc
  claims/eq_4_17_4_20.cc
  claims/sparsity.cc
  claims/chapter5.cc
  claims/comparisons.cc
  claims/reading_study.cc)
add_library(apibrm::theory ALIAS apibrm_theory)
set_target_properties(apibrm_theory PROPERTIES EXPORT_NAME theory OUTPUT_NAME apibrm_theory)
target_link_libraries(apibrm_theory PUBLIC apibrm::config PRIVATE apibrm_warnings)
