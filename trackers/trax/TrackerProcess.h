// The tracker program of a TraX session, as a child process: started with its standard input
// and output as the protocol's two streams and its standard error kept, and ended for sure.
//
// It runs in a process group of its own (so that ending it ends what it started) and dies
// with the thread that started it (PR_SET_PDEATHSIG), so neither Ctrl-C, a crash of rgbdbench,
// nor `run --isolate` killing its job's process leaves it behind. Every wait is bounded by a
// deadline, and while this side writes (a frame can be megabytes) it keeps reading the
// tracker's output, so a tracker that blocks on a full stderr pipe cannot deadlock the two.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "harness/trax/TraxMessage.h"

namespace rgbdbench::trax {

// The tracker failed the session: it crashed or exited, did not answer in time, or could not
// be started. what() says which, in one line; Tail() is the end of what it wrote.
class TrackerFailure : public std::runtime_error {
public:
    TrackerFailure(const std::string& what, std::string tail)
        : std::runtime_error(what), tail_(std::move(tail)) {}
    const std::string& Tail() const { return tail_; }

private:
    std::string tail_;
};

struct TrackerCommand {
    std::vector<std::string> argv;  // argv[0] is looked up on PATH (of the merged environment)
    std::vector<std::pair<std::string, std::string>> environment;  // added to ours, or replacing
    std::filesystem::path working_directory;                       // empty: ours
};

using Deadline = std::optional<std::chrono::steady_clock::time_point>;  // nullopt: no limit

// The longest line the tracker may write, on either stream; a longer one fails the session. A
// tracker's longest honest line is a state message with a mask, at worst about two bytes per
// pixel of the image (runs "1,1,1,..."): a 4K frame's is under 17 MB. The limit leaves room for
// that and keeps one line a runaway tracker can make us hold to about 64 MB.
inline constexpr size_t kTrackerLineLimitBytes = size_t{64} << 20;

// A deadline seconds from now; nullopt for seconds <= 0 (no limit).
Deadline DeadlineIn(double seconds);

class TrackerProcess {
public:
    // Starts the program. Throws TrackerFailure when it cannot be found or started.
    explicit TrackerProcess(const TrackerCommand& command);
    // Stop(1 s) if still running.
    ~TrackerProcess();
    TrackerProcess(const TrackerProcess&) = delete;
    TrackerProcess& operator=(const TrackerProcess&) = delete;

    // Writes text to the tracker's standard input, reading its output meanwhile. Throws
    // TrackerFailure when the tracker ends (or closes its input) first or the deadline passes.
    void Write(const std::string& text, const Deadline& deadline, const std::string& waiting_for);

    // The next protocol message the tracker writes on its standard output; lines without the
    // prefix are its own output and go to the tail. Throws TrackerFailure when it ends or
    // the deadline passes (what() names waiting_for, e.g. "its state for frame 12"), and
    // TraxProtocolError for a malformed message line.
    TraxMessage ReadMessage(const Deadline& deadline, const std::string& waiting_for);

    // Reads what the tracker has written so far, without waiting, and takes the first protocol
    // message line waiting, if any. Before a request is sent, such a line is a message no
    // request asked for (a tracker sends one reply per frame, and from protocol version 4 none
    // to an initialize). Throws TrackerFailure when its output cannot be read, or breaks the
    // line limit or the read-ahead bound.
    std::optional<std::string> TakeWaitingMessage();

    // Sends nothing more: closes its input, gives it grace_s seconds to exit, then kills its
    // process group and reads what its pipes still hold (up to half a second more, while a
    // process outside the group keeps them open), unfinished lines included. Idempotent, and
    // never throws: output it cannot read any more (a line past the limit) ends the grace
    // early, and the tail says so.
    void Stop(double grace_s) noexcept;

    // The last lines of its standard error and of its non-protocol standard output, in order,
    // each stderr line as is and each stdout line prefixed "stdout: "; "" when it wrote none.
    std::string Tail() const;

    pid_t Pid() const { return pid_; }

private:
    // Waits (up to deadline) for output; feeds what comes. false on the deadline. It reads a
    // bounded amount, so output that never stops cannot keep it: then it returns true, maybe
    // with the deadline past.
    bool Pump(const Deadline& deadline, short want_input_events);
    // Reads what fd has, up to a bounded amount (the rest waits for the next call).
    void ReadAvailable(int fd, bool is_stdout);
    // Keeps a protocol line for ReadMessage; fails when more than kReadAheadMessages messages,
    // or more than kReadAheadBytes bytes behind the first, would be waiting (a tracker sending
    // messages no request asked for).
    void ReadAhead(std::string message);
    // The first protocol line read ahead, out of the queue (which must not be empty).
    std::string TakePending();
    void AddTailLine(std::string line);
    // AddTailLine(before + text + after) where nothing may throw: out of memory, the tail goes
    // without it.
    void NoteInTail(std::string_view before, std::string_view text,
                    std::string_view after = {}) noexcept;
    int& Fd(bool is_stdout) { return is_stdout ? stdout_fd_ : stderr_fd_; }
    LineBuffer& Lines(bool is_stdout) { return is_stdout ? stdout_lines_ : stderr_lines_; }
    // Once it has ended: reads what its pipes still hold (stderr alone, or both) until they
    // close or stay quiet, for at most kLastWordsWait, since a process it left behind may hold
    // them open and keep writing. Output that cannot be read any more (a line past the limit)
    // ends it with the reason in the tail. Never throws.
    void ReadLastWords(bool with_stdout) noexcept;
    // "exited with status 1" / "was killed by signal 11 (Segmentation fault)" once it has ended
    // (waiting up to grace_s for it to), else "closed its standard output but is still
    // running".
    std::string DescribeEnd(double grace_s);
    [[noreturn]] void Fail(const std::string& what);

    pid_t pid_ = -1;
    int stdin_fd_ = -1, stdout_fd_ = -1, stderr_fd_ = -1;
    bool reaped_ = false;
    int wait_status_ = 0;
    LineBuffer stdout_lines_, stderr_lines_;
    std::deque<std::string> pending_messages_;  // protocol lines read ahead
    size_t pending_bytes_ = 0;                  // their sizes' sum
    std::deque<std::string> tail_;
    size_t tail_bytes_ = 0;
    std::string program_;
};

}  // namespace rgbdbench::trax
