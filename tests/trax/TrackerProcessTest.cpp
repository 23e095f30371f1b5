// The tracker's child process as the TraX client runs it (trackers/trax/TrackerProcess.h):
// what its end must survive.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "TrackerProcess.h"

namespace {

using rgbdbench::trax::TrackerCommand;
using rgbdbench::trax::TrackerProcess;

// A program that writes its standard output without a newline for ever, about 1 MB at a time.
TrackerCommand EndlessLine() {
    return TrackerCommand{{RGBDBENCH_TEST_PYTHON, "-c",
                           "import sys\nchunk = 'x' * (1 << 20)\nwhile True:\n"
                           "    sys.stdout.write(chunk)\n    sys.stdout.flush()\n"},
                          {},
                          {}};
}

TEST(TrackerProcess, StoppingOneThatFloodsItsOutputEndsItWithoutThrowing) {
    // While Stop waits for the program to end it drains its pipes; past the 64 MB line limit
    // that reading used to throw out of Stop, and out of the destructor (std::terminate: the
    // whole harness gone). A long grace makes sure the limit is reached while it waits.
    TrackerProcess process(EndlessLine());
    const auto start = std::chrono::steady_clock::now();
    EXPECT_NO_THROW(process.Stop(60.0));
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(waited, 50.0) << "the wait ends when its output cannot be read any more";
    EXPECT_NO_THROW(process.Stop(1.0)) << "idempotent";
}

TEST(TrackerProcess, TheDestructorStopsOneThatFloodsItsOutput) {
    // The destructor's own Stop (1 s of grace) with the tracker writing all along: had it thrown,
    // the test program would end here (std::terminate). The limit is not always reached in 1 s.
    { const TrackerProcess process(EndlessLine()); }
    SUCCEED();
}

}  // namespace
