# The parts of docs/ generated from the code (cmake/GeneratedDocs.cmake) are what the code
# generates now; scripts/update-docs.sh rewrites them.
add_test(NAME docs.GeneratedTablesAreCurrent
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:rgbdbench> -DROOT=${PROJECT_SOURCE_DIR}
          -DMODE=check "-DREQUIRED=otr.md;benchmark.md" -P ${PROJECT_SOURCE_DIR}/cmake/GeneratedDocs.cmake)

# No file outside tests/ and the CMake option refers to ../shared (a clone has none).
add_test(NAME docs.NoFileRefersToTheWorkspace
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/NoWorkspacePaths.cmake)
set_tests_properties(docs.NoFileRefersToTheWorkspace PROPERTIES
                     SKIP_REGULAR_EXPRESSION "not a git checkout")
