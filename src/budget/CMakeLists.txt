# Timing-budget analysis of the firmware on the cycle-accurate DSP (bdda budget).
file(GLOB budget_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bdda_budget STATIC ${budget_sources})
target_include_directories(bdda_budget PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bdda_budget PUBLIC bdda_sharc_iss bdda_sharc bdda_golden
                      PRIVATE bdda_warnings fmt::fmt)
bdda_cli_link(bdda_budget)
