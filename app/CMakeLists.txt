# The `apibrm` command line: one file per command, registered in the command table (command.h).
add_executable(apibrm
  main.cc
  command.cc
  flags.cc
  config_flags.cc
  check_common.cc
  run_command.cc
  svr_command.cc
  simulate_command.cc
  check_mixing.cc
  check_bound.cc
  check_rate.cc
  check_capacity.cc
  check_concentrability.cc
  check_claims.cc)
target_link_libraries(apibrm PRIVATE apibrm::experiments Boost::program_options apibrm_warnings)
