# The board's external interval timer (library bdda_sc_timer).
add_library(bdda_sc_timer STATIC interval_timer.cpp)
target_include_directories(bdda_sc_timer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
                                                ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bdda_sc_timer PUBLIC bdda_systemc PRIVATE bdda_warnings)
