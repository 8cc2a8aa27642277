# The run drivers and output writers: config → learner → files (docs/ARCHITECTURE.md).
add_library(apibrm_experiments STATIC
  durable_io.cc
  run_folder.cc
  run_output.cc
  model_file.cc
  saved_q.cc
  transitions_csv.cc
  offline_data.cc
  offline_experiment.cc
  baseline_experiment.cc
  baseline_online_experiment.cc
  baseline_tables.cc
  comparison.cc
  run_experiment.cc
  online_experiment.cc
  run_tables.cc
  run_results.cc
  continuous_outputs.cc
  continuous_tables.cc
  final_outputs.cc
  progress.cc
  run_checkpoint.cc
  sweep_plan.cc
  sweep_table.cc
  sweep_columns.cc
  sweep_selection.cc
  sweep_launch.cc
  sweep_mpi.cc
  sweep.cc)
add_library(apibrm::experiments ALIAS apibrm_experiments)
target_link_libraries(apibrm_experiments PUBLIC apibrm::config apibrm::theory PRIVATE apibrm_warnings)
# `apibrm sweep` under mpirun (experiments/sweep_mpi.cc) when Boost.MPI is found (Debian libboost-mpi-dev).
if(APIBRM_HAVE_MPI)
  target_link_libraries(apibrm_experiments PRIVATE Boost::mpi)
  set_source_files_properties(sweep_mpi.cc PROPERTIES COMPILE_DEFINITIONS APIBRM_HAVE_MPI=1)
endif()
