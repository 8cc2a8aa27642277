add_library(apibrm_theory bellman_residual.cc mixing.cc concentrability.cc concentrability_histogram.cc capacity.cc bounds.cc grid_value_iteration.cc)
add_library(apibrm::theory ALIAS apibrm_theory)
set_target_properties(apibrm_theory PROPERTIES EXPORT_NAME theory OUTPUT_NAME apibrm_theory)
target_link_libraries(apibrm_theory PUBLIC apibrm::core PRIVATE apibrm_warnings)
