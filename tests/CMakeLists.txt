# Tests mirror the source tree. Golden tests read the repository's data/; the few that need large
# real data (PTB bag1) read RGBDBENCH_SHARED_DATA_DIR and skip with a message without it.
include(GoogleTest)
add_subdirectory(metrics)
add_subdirectory(report)
add_subdirectory(plugins)
add_subdirectory(harness)
add_subdirectory(trackers)
add_subdirectory(slurm)
add_subdirectory(layers)
add_subdirectory(trax)
add_subdirectory(docs)
