# core/config/: the JSON config file of `rlbridge run` and how command-line flags override it.
add_library(rlbridge_config run_settings.cc)
target_link_libraries(rlbridge_config PUBLIC rlbridge_reporting PRIVATE nlohmann_json::nlohmann_json)
