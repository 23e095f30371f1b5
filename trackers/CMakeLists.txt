# One folder per plugin; each builds a shared library into build/plugins/.
add_subdirectory(common)
add_subdirectory(opencv)
add_subdirectory(example)
add_subdirectory(otr)
add_subdirectory(trax)
