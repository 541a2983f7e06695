# core/: the SystemC-free instruction-set simulator (library bdda_sharc_iss).
# *.cpp here: the sc_module around it (library bdda_sc_adsp21062).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/CMakeLists.txt)
  add_subdirectory(core)
endif()
file(GLOB wrapper_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(wrapper_sources)
  add_library(bdda_sc_adsp21062 STATIC ${wrapper_sources})
  target_include_directories(bdda_sc_adsp21062 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(bdda_sc_adsp21062 PUBLIC bdda_sharc_iss bdda_sc_idt7024 bdda_systemc PRIVATE bdda_warnings)
endif()
