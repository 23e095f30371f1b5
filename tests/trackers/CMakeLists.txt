# Tests of the tracker libraries, mirroring trackers/.
add_subdirectory(otr)
