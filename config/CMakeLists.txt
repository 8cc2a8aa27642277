add_library(apibrm_config config.cc option_fields.cc setup.cc learner_options.cc evaluation_settings.cc baseline_options.cc
            choices.cc)
add_library(apibrm::config ALIAS apibrm_config)
set_target_properties(apibrm_config PROPERTIES EXPORT_NAME config OUTPUT_NAME apibrm_config)
target_link_libraries(apibrm_config PUBLIC apibrm::core tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                      PRIVATE apibrm_warnings)
target_compile_definitions(apibrm_config PUBLIC APIBRM_VERSION="${PROJECT_VERSION}")
