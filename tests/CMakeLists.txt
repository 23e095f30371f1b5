# Tests mirror the source tree. Data-dependent tests read ../shared/data and skip without it.
include(GoogleTest)
add_subdirectory(metrics)
add_subdirectory(report)
add_subdirectory(plugins)
add_subdirectory(harness)
add_subdirectory(trackers)
add_subdirectory(slurm)
add_subdirectory(layers)
