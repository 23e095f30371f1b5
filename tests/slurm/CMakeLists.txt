# The Slurm scale-out end to end (scripts/slurm/ on a single-node cluster started on this
# machine). Opt-in: without RGBDBENCH_TEST_SLURM=1 the script exits 77 and ctest reports it as
# skipped, because it installs Debian packages and starts daemons as root. It needs the plugins
# of the sweep (opencv, example) in the binary's plugins folder.
add_test(NAME slurm.ArrayMatchesLocalRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/SlurmTest.sh $<TARGET_FILE:rgbdbench> ${PROJECT_SOURCE_DIR})
# The script bounds its own waits (300 s for the sweep); the rest is apt-get on a fresh machine.
set_tests_properties(slurm.ArrayMatchesLocalRun PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
