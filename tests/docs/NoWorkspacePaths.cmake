# cmake -DROOT=<repository> -P NoWorkspacePaths.cmake
#
# A clone has nothing beside it: no file of the repository may send a reader or a config to
# ../shared (the development workspace's data and specs), except the tests' real-data path
# (tests/, and the CMake option in CMakeLists.txt files). Lists every offending line. Says "not a
# git checkout" (ctest: skipped) when ROOT is not one, since the tracked files are what it reads.
cmake_minimum_required(VERSION 3.22)

find_package(Git QUIET)
if(NOT GIT_FOUND OR NOT EXISTS "${ROOT}/.git")
  message("not a git checkout; nothing to check")
  return()
endif()
execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${ROOT}" grep -n -I -e "\\.\\./shared" -- .
                        ":(exclude)tests/**" ":(exclude)**/CMakeLists.txt" ":(exclude)CMakeLists.txt"
                RESULT_VARIABLE rc OUTPUT_VARIABLE found ERROR_VARIABLE errors)
if(rc EQUAL 0)
  message("${found}")
  message(FATAL_ERROR "these files refer to ../shared, which a clone does not have: ship the "
                      "data in data/, cite docs/, or name a user's data folder with a hint")
elseif(NOT rc EQUAL 1)
  message(FATAL_ERROR "git grep failed (${rc}): ${errors}")
endif()
