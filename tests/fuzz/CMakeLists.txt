# libFuzzer targets (README "Fuzzing"): built by the fuzz preset (clang, ASan + UBSan on every
# library, -fsanitize=fuzzer on the targets); run by tests/fuzz/run.sh.
function(apibrm_fuzz name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE apibrm_cli)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

apibrm_fuzz(config_fuzz config_fuzz.cc)
apibrm_fuzz(libsvm_fuzz libsvm_fuzz.cc)
apibrm_fuzz(mixing_csv_fuzz mixing_csv_fuzz.cc)
apibrm_fuzz(transitions_csv_fuzz transitions_csv_fuzz.cc)
foreach(model model linear_model fqi_model)
  apibrm_fuzz(${model}_fuzz model_fuzz.cc)
  target_compile_definitions(${model}_fuzz PRIVATE APIBRM_MODEL_FILE="${model}.json")
endforeach()
target_compile_definitions(fqi_model_fuzz PRIVATE
  APIBRM_FQI_DATA="${CMAKE_CURRENT_SOURCE_DIR}/corpus/fqi_model_data/transitions.csv")
