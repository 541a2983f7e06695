# The `bdda` CLI. Each subcommand lives in its own cmd_*.cpp and registers itself
# (see command.h), so parts add commands without touching main.cpp.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(bdda main.cpp command.cpp motion_options.cpp board_job.cpp regress_paths.cpp
               regress_coverage.cpp timing_option.cpp budget_sensitivity.cpp budget_compare.cpp
               flags_csv.cpp
               ${command_sources})
target_include_directories(bdda PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bdda PRIVATE BDDA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bdda PRIVATE bdda_warnings bdda_golden CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json bdda_report)
# Each part appends its library to this list in its own CMakeLists (bdda_cli_link(...)).
get_property(cli_libs GLOBAL PROPERTY BDDA_CLI_LIBRARIES)
target_link_libraries(bdda PRIVATE ${cli_libs})
target_sources(bdda PRIVATE regress_merge.cpp)  # bdda regress --merge (docs/regress.md)
