add_subdirectory(bdda)
