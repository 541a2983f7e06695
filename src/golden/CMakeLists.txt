# The golden model: NURBS, CAM, blocks, DDA, feed filter, baselines, analyses, trace I/O, G-code.
file(GLOB golden_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bdda_golden STATIC ${golden_sources})
target_include_directories(bdda_golden PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bdda_golden PUBLIC bdda_base Eigen3::Eigen PRIVATE bdda_warnings fmt::fmt bdda_io
                                                  OpenSSL::Crypto)
bdda_cli_link(bdda_golden)
