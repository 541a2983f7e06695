# Firmware images, assembled at build time by our own assembler (`bdda sharc-as`) into
# ${CMAKE_BINARY_DIR}/firmware/<name>.img (text image, docs/sharc-image-format.md).
#
#   bdda_firmware_image(<name> <source.asm> [INCLUDE dir...])
# adds target firmware_<name> (built by default) and sets BDDA_FIRMWARE_IMAGE_<name> (cache) to
# the image path. firmware/ is always on the include path (dpram_protocol.h).
set(BDDA_FIRMWARE_DIR ${CMAKE_BINARY_DIR}/firmware CACHE INTERNAL "")
function(bdda_firmware_image name source)
  cmake_parse_arguments(ARG "" "" "INCLUDE" ${ARGN})
  get_filename_component(source ${source} ABSOLUTE)
  get_filename_component(source_dir ${source} DIRECTORY)
  set(image ${BDDA_FIRMWARE_DIR}/${name}.img)
  set(includes -I ${PROJECT_SOURCE_DIR}/firmware -I ${source_dir})
  foreach(dir ${ARG_INCLUDE})
    list(APPEND includes -I ${dir})
  endforeach()
  file(GLOB headers ${PROJECT_SOURCE_DIR}/firmware/*.h ${source_dir}/*.inc ${source_dir}/*.h)
  add_custom_command(
    OUTPUT ${image}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${BDDA_FIRMWARE_DIR}
    COMMAND $<TARGET_FILE:bdda> sharc-as ${source} -o ${image} --listing ${BDDA_FIRMWARE_DIR}/${name}.lst
            --map ${BDDA_FIRMWARE_DIR}/${name}.map ${includes}
    DEPENDS ${source} ${headers} bdda
    COMMENT "Assembling firmware ${name}"
    VERBATIM)
  add_custom_target(firmware_${name} ALL DEPENDS ${image})
  set(BDDA_FIRMWARE_IMAGE_${name} ${image} CACHE INTERNAL "")
endfunction()

bdda_firmware_image(bdda ${CMAKE_CURRENT_SOURCE_DIR}/bdda.asm)

# Where `bdda board` finds the firmware (bdda_firmware_paths.h): the image built above and, if it
# is missing, the source to assemble at run time.
set(BDDA_FIRMWARE_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/bdda.asm)
configure_file(firmware_paths.h.in ${BDDA_FIRMWARE_DIR}/include/bdda_firmware_paths.h @ONLY)
add_library(bdda_firmware_paths INTERFACE)
target_include_directories(bdda_firmware_paths INTERFACE ${BDDA_FIRMWARE_DIR}/include)
bdda_cli_link(bdda_firmware_paths)
