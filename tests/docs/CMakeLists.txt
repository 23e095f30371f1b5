# The parts of docs/ generated from the code (cmake/GeneratedDocs.cmake) are what the code
# generates now; scripts/update-docs.sh rewrites them.
add_test(NAME docs.GeneratedTablesAreCurrent
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:rgbdbench> -DROOT=${PROJECT_SOURCE_DIR}
          -DMODE=check "-DREQUIRED=otr.md;benchmark.md" -P ${PROJECT_SOURCE_DIR}/cmake/GeneratedDocs.cmake)
