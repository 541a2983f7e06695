# SystemC models, one folder per chip (adsp21062, idt7024, timer, host) and the board top.
# A part registers itself simply by having a CMakeLists.txt here.
file(GLOB part_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT part_lists)
foreach(part_list ${part_lists})
  get_filename_component(part_dir ${part_list} DIRECTORY)
  add_subdirectory(${part_dir})
endforeach()
