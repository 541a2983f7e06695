# Regression campaigns (docs/regress.md): case generator, case files, expectations, comparison,
# shrinking and the campaign's reports. The paths themselves run in apps/bdda/regress_paths.cpp.
file(GLOB regress_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bdda_regress STATIC ${regress_sources})
target_include_directories(bdda_regress PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bdda_regress PUBLIC bdda_golden bdda_report nlohmann_json::nlohmann_json
                      PRIVATE bdda_warnings fmt::fmt)
bdda_cli_link(bdda_regress)
