# The base library and the parts that must stand on it alone (issue 16).
add_test(NAME base.iss_and_assembler_stand_alone
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DEXE=iss_conformance -P ${CMAKE_CURRENT_SOURCE_DIR}/stands_alone.cmake)
set_tests_properties(base.iss_and_assembler_stand_alone PROPERTIES LABELS "base")
