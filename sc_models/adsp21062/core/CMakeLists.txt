# bdda_sharc_iss: the ADSP-21062 instruction-set simulator, plain C++ (no SystemC).
# Headers are included as "adsp21062/core/<name>.h"; it decodes through the shared
# instruction table of bdda_sharc (include/bdda/sharc/isa.h).
file(GLOB iss_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bdda_sharc_iss STATIC ${iss_sources})
target_include_directories(bdda_sharc_iss PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(bdda_sharc_iss PUBLIC bdda_sharc PRIVATE bdda_warnings nlohmann_json::nlohmann_json)
bdda_cli_link(bdda_sharc_iss)
