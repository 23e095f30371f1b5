// The tracker's child process as the TraX client runs it (trackers/trax/TrackerProcess.h):
// what its end must survive, and the deadlines a tracker's output must not outrun.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "TrackerProcess.h"

namespace {

using rgbdbench::trax::DeadlineIn;
using rgbdbench::trax::TrackerCommand;
using rgbdbench::trax::TrackerFailure;
using rgbdbench::trax::TrackerProcess;

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

TrackerCommand Python(const std::string& program) {
    return TrackerCommand{{RGBDBENCH_TEST_PYTHON, "-c", program}, {}, {}};
}

// A program that writes its standard output without a newline for ever, about 1 MB at a time.
TrackerCommand EndlessLine() {
    return Python("import sys\nchunk = 'x' * (1 << 20)\nwhile True:\n"
                  "    sys.stdout.write(chunk)\n    sys.stdout.flush()\n");
}

// A program that writes short lines (none a message) to its standard output faster than they
// can be read (a megabyte at a time into a pipe it makes as large), reading nothing. It gives
// up after a minute, so that a read that cannot stop fails its test instead of hanging it.
TrackerCommand EndlessLines() {
    return Python("import fcntl, os, time\n"
                  "try:\n    fcntl.fcntl(1, getattr(fcntl, 'F_SETPIPE_SZ', 1031), 1 << 20)\n"
                  "except OSError:\n    pass\n"
                  "block = b'x\\n' * (1 << 19)\nend = time.time() + 60\n"
                  "while time.time() < end:\n    os.write(1, block)\n");
}

// A program that sends protocol messages no request asked for, without pause and reading
// nothing, some 23 000 at a time; it gives up after a minute.
TrackerCommand EndlessMessages() {
    return Python("import os, time\n"
                  "block = b'@@TRAX:state \"1,2,3,4\"\\n' * (1 << 15)\n"
                  "end = time.time() + 60\n"
                  "while time.time() < end:\n    os.write(1, block)\n");
}

// The message of the TrackerFailure that call throws, or "" when it throws none.
template <typename Call>
std::string FailureOf(Call call) {
    try {
        call();
    } catch (const TrackerFailure& e) {
        return e.what();
    }
    return "";
}

TEST(TrackerProcess, StoppingOneThatFloodsItsOutputEndsItWithoutThrowing) {
    // While Stop waits for the program to end it drains its pipes; past the 64 MB line limit
    // that reading used to throw out of Stop, and out of the destructor (std::terminate: the
    // whole harness gone). A long grace makes sure the limit is reached while it waits.
    TrackerProcess process(EndlessLine());
    const auto start = Clock::now();
    EXPECT_NO_THROW(process.Stop(60.0));
    EXPECT_LT(SecondsSince(start), 50.0) << "the wait ends when its output cannot be read any more";
    // Why it was killed before its grace was up, for the error message that shows the tail.
    EXPECT_NE(process.Tail().find("wrote a line of more than 64 MB on its standard output"),
              std::string::npos)
        << process.Tail().substr(0, 1000);
    EXPECT_NO_THROW(process.Stop(1.0)) << "idempotent";
}

TEST(TrackerProcess, TheDestructorStopsOneThatFloodsItsOutput) {
    // The destructor's own Stop (1 s of grace) with the tracker writing all along: had it thrown,
    // the test program would end here (std::terminate). The limit is not always reached in 1 s.
    { const TrackerProcess process(EndlessLine()); }
    SUCCEED();
}

TEST(TrackerProcess, AFloodOfLinesDoesNotHoldAReadPastItsDeadline) {
    // Its output was read until the pipe was empty, which a fast enough writer never lets it
    // be: the read never came back to look at the clock. The bounds are loose on purpose (a
    // loaded machine); the flood lasts a minute.
    TrackerProcess process(EndlessLines());
    const auto start = Clock::now();
    const std::string failure =
        FailureOf([&] { process.ReadMessage(DeadlineIn(1.0), "its hello"); });
    EXPECT_LT(SecondsSince(start), 20.0);
    EXPECT_EQ(failure, "did not send its hello within the time limit");
    EXPECT_NE(process.Tail().find("stdout: x\n"), std::string::npos) << "what it wrote is kept";
}

TEST(TrackerProcess, AFloodOfLinesDoesNotHoldAWritePastItsDeadline) {
    // The same while writing to it: it reads nothing, so the write waits for room in its input
    // and reads its output meanwhile.
    TrackerProcess process(EndlessLines());
    const auto start = Clock::now();
    const std::string failure =
        FailureOf([&] { process.Write(std::string(4 << 20, 'a'), DeadlineIn(1.0), "frame 1"); });
    EXPECT_LT(SecondsSince(start), 20.0);
    EXPECT_EQ(failure, "did not read frame 1 within the time limit");
}

TEST(TrackerProcess, AnEndIsReportedWhileWhatItLeftBehindKeepsWritingToItsStderr) {
    // It exits, leaving behind a process of its own group that holds its standard error open
    // and writes to it (for a minute, so that a wait for the end of that stream fails instead
    // of hanging; it exits only once that process has begun writing). Its end is told without
    // waiting for that stream to end; Stop then ends the process it left (its group).
    TrackerProcess process(Python(R"(import subprocess, sys
writer = """
import sys, time
sys.stderr.write("left behind\\n")
print("writing", flush=True)
end = time.time() + 60
while time.time() < end:
    sys.stderr.write("left behind\\n")
"""
left = subprocess.Popen([sys.executable, "-c", writer], stdin=subprocess.DEVNULL,
                        stdout=subprocess.PIPE)
left.stdout.readline()
sys.exit(3)
)"));
    const auto start = Clock::now();
    const std::string failure =
        FailureOf([&] { process.ReadMessage(DeadlineIn(30.0), "its hello"); });
    EXPECT_LT(SecondsSince(start), 20.0);
    EXPECT_EQ(failure, "exited with status 3 before sending its hello");
    EXPECT_NE(process.Tail().find("left behind"), std::string::npos) << process.Tail();
    EXPECT_NO_THROW(process.Stop(1.0));
}

// What a tracker writes as it is stopped reaches the tail, also when its last line has no
// newline and a process it started outside its process group (so not killed with it) keeps
// its pipes open, so that no end of file flushes that line: after the end, Stop reads what the
// pipes still hold and keeps the unfinished lines, and returns once they are quiet. Several
// runs, because the end may come before or after any read.
TEST(TrackerProcess, ItsLastWordsWhenStoppedAreInTheTailEvenWithoutANewline) {
    for (int run = 0; run < 8; ++run) {
        TrackerProcess process(Python("import os, subprocess, sys\nsys.stdin.read()\n"
                                      "subprocess.Popen(['sleep', '3'], start_new_session=True)\n"
                                      "os.write(2, b'going down\\nno newline at the end')\n"
                                      "os.write(1, b'half a line on stdout')\nos._exit(0)\n"));
        const auto start = Clock::now();
        process.Stop(5.0);
        // It ends within its grace; the pipes held open cost at most the half second of reading.
        EXPECT_LT(SecondsSince(start), 2.9) << "run " << run;
        const std::string tail = process.Tail();
        // Lines of the two streams may interleave in either order.
        for (const char* line : {"going down", "no newline at the end"})
            EXPECT_NE(tail.find(line), std::string::npos) << "run " << run << ": " << tail;
        EXPECT_NE(tail.find("stdout: half a line on stdout"), std::string::npos)
            << "run " << run << ": " << tail;
    }
}

TEST(TrackerProcess, MessagesNoRequestAskedForAreBounded) {
    // While it is written to, its output is read and its messages are kept for ReadMessage.
    // One that sends them unasked, without end, had them all kept until the write's deadline
    // (1.4 GB in 5 s); an honest tracker sends one per request, so past 1024 waiting the
    // session fails at once, and says why. The bounds are loose on purpose (a loaded machine).
    TrackerProcess process(EndlessMessages());
    const auto start = Clock::now();
    const std::string failure =
        FailureOf([&] { process.Write(std::string(4 << 20, 'a'), DeadlineIn(10.0), "frame 1"); });
    EXPECT_LT(SecondsSince(start), 8.0) << "it fails long before the deadline";
    // 1025 lines of 22 bytes (without their newlines): 22 KiB.
    EXPECT_EQ(failure, "kept sending protocol messages no request asked for (1025 waiting, 22 "
                       "KiB); a tracker sends one per request");
}

TEST(TrackerProcess, OneMessageAsLongAsTheLineLimitIsTaken) {
    // The first message waiting answers the request being made; only the line limit bounds it
    // (a state with a mask can be megabytes), however many bytes the messages behind it may
    // hold. This one is a line of just over 64 MB, which the line check (made once per read)
    // lets through.
    TrackerProcess process(
        Python("import os, sys\nline = b'@@TRAX:state \"' + b'1' * ((64 << 20) + 100) + b'\"\\n'\n"
               "os.write(1, line)\nsys.stdin.read()\n"));
    std::string failure;
    try {
        process.ReadMessage(DeadlineIn(60.0), "its state");
    } catch (const TrackerFailure& e) {
        failure = e.what();
    } catch (const std::exception&) {  // not a valid region: the message was taken
    }
    EXPECT_EQ(failure, "");
}

}  // namespace
