#include "TrackerProcess.h"

#include "harness/common/Error.h"
#include "harness/common/Pipe.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string_view>
#include <thread>

extern char** environ;

namespace rgbdbench::trax {

namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kTailLines = 40;
constexpr size_t kTailBytes = 8000;
constexpr size_t kTailLineLength = 400;

// What one ReadAvailable reads at most, so that a tracker writing faster than we read still lets
// the caller look at its deadline (cutting that much into lines takes well under a second).
constexpr size_t kReadBytesPerCall = size_t{1} << 20;

// The most protocol messages read ahead of the one ReadMessage is waiting for. An honest
// tracker sends one per request and then waits for the next (besides, at most, a quit of its
// own before it exits), so it is never more than a message or two ahead; a tracker that keeps
// sending them unasked while it is being written to (Write reads its output meanwhile) would
// otherwise have us hold all it sends until the deadline, or without end when there is none.
// The bytes waiting behind the first message are bounded by the line limit.
constexpr size_t kReadAheadMessages = 1024;
constexpr size_t kReadAheadBytes = kTrackerLineLimitBytes;

// How long, once it has ended, its pipes are still read for its last words (DescribeEnd: its
// standard error; Stop: both): a process it left behind may hold them open and keep writing.
constexpr auto kLastWordsWait = std::chrono::milliseconds(500);

// Blocks SIGPIPE in this thread while it writes to a pipe whose reader may be gone, so the
// write fails with EPIPE instead of killing rgbdbench; a SIGPIPE this raised is consumed.
class SigpipeBlocked {
public:
    SigpipeBlocked() {
        sigemptyset(&pipe_);
        sigaddset(&pipe_, SIGPIPE);
        pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
        sigset_t pending;
        sigpending(&pending);
        was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    }
    ~SigpipeBlocked() {
        sigset_t pending;
        sigpending(&pending);
        if (!was_pending_ && sigismember(&pending, SIGPIPE) == 1) {
            const timespec zero{0, 0};
            while (sigtimedwait(&pipe_, nullptr, &zero) < 0 && errno == EINTR) {
            }
        }
        pthread_sigmask(SIG_SETMASK, &old_, nullptr);
    }
    SigpipeBlocked(const SigpipeBlocked&) = delete;
    SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;

private:
    sigset_t pipe_{}, old_{};
    bool was_pending_ = false;
};

bool IsExecutableFile(const std::string& path) {
    struct stat info {};
    return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
           access(path.c_str(), X_OK) == 0;
}

// argv[0] as execve needs it: a name with a '/' as given (relative to the working directory),
// else the first executable of that name on PATH.
std::string ResolveProgram(const std::string& name, const std::string& path_variable,
                           const std::filesystem::path& working_directory) {
    if (name.find('/') != std::string::npos) {
        const std::filesystem::path path =
            std::filesystem::path(name).is_absolute() || working_directory.empty()
                ? std::filesystem::path(name)
                : working_directory / name;
        if (!IsExecutableFile(path.string()))
            throw TrackerFailure(
                "cannot start the tracker: '" + path.string() + "' is not an executable file", "");
        return name;
    }
    size_t start = 0;
    while (start <= path_variable.size()) {
        const size_t colon = std::min(path_variable.find(':', start), path_variable.size());
        std::string folder = path_variable.substr(start, colon - start);
        if (folder.empty()) folder = ".";
        const std::string candidate = folder + "/" + name;
        if (IsExecutableFile(candidate)) return candidate;
        start = colon + 1;
    }
    throw TrackerFailure(
        "cannot start the tracker: '" + name + "' is not on PATH (" + path_variable + ")", "");
}

std::string Describe(int status) {
    if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) {
        const int signal = WTERMSIG(status);
        const char* name = strsignal(signal);
        return "was killed by signal " + std::to_string(signal) + " (" + (name ? name : "unknown") +
               ")";
    }
    return "ended (wait status " + std::to_string(status) + ")";
}

int MillisecondsUntil(const Deadline& deadline) {
    if (!deadline) return -1;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
    return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left + 1, 1 << 30));
}

bool Passed(const Deadline& deadline) { return deadline && Clock::now() >= *deadline; }

}  // namespace

Deadline DeadlineIn(double seconds) {
    if (!(seconds > 0)) return std::nullopt;
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(std::min(seconds, 1e7)));
}

TrackerProcess::TrackerProcess(const TrackerCommand& command) {
    if (command.argv.empty() || command.argv[0].empty())
        throw TrackerFailure("cannot start the tracker: the command is empty", "");
    program_ = command.argv[0];

    // The environment: ours, with the command's variables added or replaced.
    std::map<std::string, std::string> variables;
    for (char** e = environ; e && *e; ++e) {
        const std::string entry = *e;
        const size_t equals = entry.find('=');
        if (equals != std::string::npos)
            variables[entry.substr(0, equals)] = entry.substr(equals + 1);
    }
    for (const auto& [key, value] : command.environment) variables[key] = value;
    const auto path = variables.find("PATH");
    const std::string resolved = ResolveProgram(
        program_, path == variables.end() ? "/usr/local/bin:/usr/bin:/bin" : path->second,
        command.working_directory);
    if (!command.working_directory.empty() &&
        !std::filesystem::is_directory(command.working_directory))
        throw TrackerFailure("cannot start the tracker: working_directory '" +
                                 command.working_directory.string() + "' is not a folder",
                             "");

    // Everything the child needs, built before fork: after it, only async-signal-safe calls.
    std::vector<std::string> environment_strings;
    for (const auto& [key, value] : variables) environment_strings.push_back(key + "=" + value);
    std::vector<char*> envp, argv;
    for (std::string& s : environment_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<std::string> arguments = command.argv;
    for (std::string& s : arguments) argv.push_back(s.data());
    argv.push_back(nullptr);
    const std::string directory = command.working_directory.string();

    harness::Pipe in, out, err, status;
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0)
        throw TrackerFailure("cannot start the tracker: fork: " + harness::ErrnoText(errno), "");
    if (pid == 0) {
        setpgid(0, 0);
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(127);
        sigset_t none;
        sigemptyset(&none);
        sigprocmask(SIG_SETMASK, &none, nullptr);
        struct sigaction fallback {};
        fallback.sa_handler = SIG_DFL;
        for (int s : {SIGPIPE, SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGCHLD})
            sigaction(s, &fallback, nullptr);
        // dup2 clears close-on-exec on the copies: the program keeps exactly 0, 1 and 2.
        if (dup2(in.read, 0) < 0 || dup2(out.write, 1) < 0 || dup2(err.write, 2) < 0) {
            const int e = errno;
            (void)!write(status.write, &e, sizeof e);
            _exit(127);
        }
        if (!directory.empty() && chdir(directory.c_str()) != 0) {
            const int e = errno;
            (void)!write(status.write, &e, sizeof e);
            _exit(127);
        }
        execve(resolved.c_str(), argv.data(), envp.data());
        const int e = errno;
        (void)!write(status.write, &e, sizeof e);
        _exit(127);
    }
    pid_ = pid;
    setpgid(pid, pid);  // also here, so that the group exists before we might signal it
    in.CloseRead();
    out.CloseWrite();
    err.CloseWrite();
    status.CloseWrite();
    int child_errno = 0;
    ssize_t n;
    while ((n = read(status.read, &child_errno, sizeof child_errno)) < 0 && errno == EINTR) {
    }
    if (n > 0) {  // exec failed: the pipe carried errno instead of closing on exec
        waitpid(pid_, &wait_status_, 0);
        reaped_ = true;
        throw TrackerFailure(
            "cannot start the tracker '" + resolved + "': " + harness::ErrnoText(child_errno), "");
    }
    stdin_fd_ = in.TakeWrite();
    stdout_fd_ = out.TakeRead();
    stderr_fd_ = err.TakeRead();
    for (int fd : {stdin_fd_, stdout_fd_, stderr_fd_})
        fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
}

TrackerProcess::~TrackerProcess() { Stop(1.0); }

void TrackerProcess::AddTailLine(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() > kTailLineLength) line = line.substr(0, kTailLineLength) + "...";
    tail_bytes_ += line.size() + 1;
    tail_.push_back(std::move(line));
    while (tail_.size() > kTailLines || (tail_bytes_ > kTailBytes && tail_.size() > 1)) {
        tail_bytes_ -= tail_.front().size() + 1;
        tail_.pop_front();
    }
}

void TrackerProcess::NoteInTail(std::string_view before, std::string_view text,
                                std::string_view after) noexcept {
    try {
        std::string line(before);
        line.append(text).append(after);
        AddTailLine(std::move(line));
    } catch (const std::exception&) {  // out of memory: the tail goes without it
    }
}

std::string TrackerProcess::Tail() const {
    std::string text;
    for (const std::string& line : tail_) text += (text.empty() ? "" : "\n") + line;
    return text;
}

void TrackerProcess::ReadAvailable(int fd, bool is_stdout) {
    char buffer[65536];
    for (size_t read_bytes = 0; read_bytes < kReadBytesPerCall;) {
        const ssize_t n = read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return;  // EAGAIN: all read
        if (n == 0) {       // end of file
            std::string rest = Lines(is_stdout).TakeRest();
            close(fd);
            Fd(is_stdout) = -1;
            if (!rest.empty()) {
                if (is_stdout && rest.rfind(kTraxPrefix, 0) == 0) ReadAhead(std::move(rest));
                else AddTailLine(is_stdout ? "stdout: " + rest : std::move(rest));
            }
            return;
        }
        read_bytes += static_cast<size_t>(n);
        LineBuffer& lines = Lines(is_stdout);
        lines.Append(buffer, static_cast<size_t>(n));
        while (std::optional<std::string> line = lines.NextLine()) {
            if (is_stdout && line->rfind(kTraxPrefix, 0) == 0) ReadAhead(std::move(*line));
            else AddTailLine(is_stdout ? "stdout: " + *line : std::move(*line));
        }
        if (lines.PendingSize() > kTrackerLineLimitBytes)
            Fail("wrote a line of more than " + std::to_string(kTrackerLineLimitBytes >> 20) +
                 " MB on its " + (is_stdout ? "standard output" : "standard error"));
    }
}

void TrackerProcess::ReadAhead(std::string message) {
    // The first message waiting is the answer to the request being made: the line limit
    // bounds it.
    if (!pending_messages_.empty() && (pending_messages_.size() >= kReadAheadMessages ||
                                       pending_bytes_ + message.size() > kReadAheadBytes))
        Fail("kept sending protocol messages no request asked for (" +
             std::to_string(pending_messages_.size() + 1) + " waiting, " +
             std::to_string((pending_bytes_ + message.size()) >> 10) +
             " KiB); a tracker sends one per request");
    const size_t size = message.size();
    pending_messages_.push_back(std::move(message));
    pending_bytes_ += size;
}

bool TrackerProcess::Pump(const Deadline& deadline, short want_input_events) {
    pollfd fds[3] = {
        {stdout_fd_, POLLIN, 0}, {stderr_fd_, POLLIN, 0}, {stdin_fd_, want_input_events, 0}};
    const nfds_t count = want_input_events ? 3 : 2;
    while (true) {
        const int ready = poll(fds, count, MillisecondsUntil(deadline));
        if (ready < 0 && errno == EINTR) continue;
        if (ready < 0) Fail("could not be watched: poll: " + harness::ErrnoText(errno));
        if (ready == 0) return false;
        break;
    }
    if (fds[0].fd >= 0 && fds[0].revents) ReadAvailable(stdout_fd_, true);
    if (fds[1].fd >= 0 && fds[1].revents) ReadAvailable(stderr_fd_, false);
    return true;
}

void TrackerProcess::ReadLastWords(bool with_stdout) noexcept {
    // One stream at a time: output that cannot be read any more ends the reading of its own
    // stream only, and a stream already past the limit (it ended Stop's wait) is not read again.
    const auto stop_reading = [this](bool is_stdout) {
        close(Fd(is_stdout));
        Fd(is_stdout) = -1;
    };
    const auto read = [&](bool is_stdout) {
        try {
            ReadAvailable(Fd(is_stdout), is_stdout);
        } catch (const std::exception& e) {
            stop_reading(is_stdout);
            NoteInTail("(rgbdbench stopped reading it: it ", e.what(), ")");
        }
    };
    for (const bool is_stdout : {false, true})
        if (Fd(is_stdout) >= 0 && Lines(is_stdout).PendingSize() > kTrackerLineLimitBytes)
            stop_reading(is_stdout);
    const auto until = Clock::now() + kLastWordsWait;
    while ((stderr_fd_ >= 0 || (with_stdout && stdout_fd_ >= 0)) && Clock::now() < until) {
        pollfd fds[2] = {{stderr_fd_, POLLIN, 0}, {with_stdout ? stdout_fd_ : -1, POLLIN, 0}};
        const int ready = poll(fds, 2, 50);  // entries with fd -1 are ignored
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) break;  // quiet (or poll failing): it has said what it had to say
        if (fds[0].fd >= 0 && fds[0].revents) read(false);
        if (fds[1].fd >= 0 && fds[1].revents) read(true);
    }
}

std::string TrackerProcess::DescribeEnd(double grace_s) {
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(grace_s));
    while (!reaped_) {
        const pid_t waited = waitpid(pid_, &wait_status_, WNOHANG);
        if (waited == pid_) {
            reaped_ = true;
            break;
        }
        if (waited < 0 && errno != EINTR) break;
        if (Clock::now() >= until) break;
        // Keep its stderr flowing: its last words are what the message needs.
        if (stderr_fd_ >= 0) {
            pollfd fd{stderr_fd_, POLLIN, 0};
            if (poll(&fd, 1, 10) > 0) ReadAvailable(stderr_fd_, false);
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    if (reaped_) {
        ReadLastWords(false);  // what it wrote just before it ended
        return Describe(wait_status_);
    }
    return "closed its standard output but is still running";
}

void TrackerProcess::Fail(const std::string& what) { throw TrackerFailure(what, Tail()); }

void TrackerProcess::Write(const std::string& text, const Deadline& deadline,
                           const std::string& waiting_for) {
    const SigpipeBlocked blocked;
    size_t written = 0;
    while (written < text.size()) {
        if (stdin_fd_ < 0) Fail("closed its standard input");
        const ssize_t n = write(stdin_fd_, text.data() + written, text.size() - written);
        if (n > 0) {
            written += static_cast<size_t>(n);
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && errno == EPIPE) Fail(DescribeEnd(1.0) + " while being sent " + waiting_for);
        if (n < 0 && errno != EAGAIN) Fail("could not be written to: " + harness::ErrnoText(errno));
        if (Passed(deadline) || !Pump(deadline, POLLOUT))
            Fail("did not read " + waiting_for + " within the time limit");
        if (stdout_fd_ < 0) Fail(DescribeEnd(1.0) + " while being sent " + waiting_for);
    }
}

TraxMessage TrackerProcess::ReadMessage(const Deadline& deadline, const std::string& waiting_for) {
    while (true) {
        if (!pending_messages_.empty()) {
            const std::string line = TakePending();
            std::optional<TraxMessage> message = ParseTraxLine(line);
            if (message) return std::move(*message);
            continue;
        }
        if (stdout_fd_ < 0) Fail(DescribeEnd(1.0) + " before sending " + waiting_for);
        // Past the deadline Pump still reads what is there once, so a message that came in
        // time is taken; output that never stops (it reads a bounded amount each time) ends
        // here. Late is decided before that read: a read that began in time and ended after
        // the deadline is not the last chance.
        const bool late = Passed(deadline);
        const bool in_time = Pump(deadline, 0);
        if (!in_time || (late && pending_messages_.empty() && stdout_fd_ >= 0))
            Fail("did not send " + waiting_for + " within the time limit");
    }
}

std::optional<std::string> TrackerProcess::TakeWaitingMessage() {
    if (pending_messages_.empty() && stdout_fd_ >= 0) Pump(Clock::now(), 0);
    if (pending_messages_.empty()) return std::nullopt;
    return TakePending();
}

std::string TrackerProcess::TakePending() {
    std::string line = std::move(pending_messages_.front());
    pending_messages_.pop_front();
    pending_bytes_ -= line.size();
    return line;
}

void TrackerProcess::Stop(double grace_s) noexcept {
    if (pid_ < 0) return;
    if (stdin_fd_ >= 0) {
        close(stdin_fd_);  // end of its input: a well-behaved tracker exits
        stdin_fd_ = -1;
    }
    if (!reaped_) {
        const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(grace_s));
        while (!reaped_) {
            const pid_t waited = waitpid(pid_, &wait_status_, WNOHANG);
            if (waited == pid_ || (waited < 0 && errno == ECHILD)) {
                reaped_ = true;
                break;
            }
            if (Clock::now() >= until) break;
            if (stdout_fd_ >= 0 || stderr_fd_ >= 0) {
                // Read only so that a full pipe does not keep it from exiting: output that
                // cannot be read (a line past the limit, poll failing) ends the wait and it is
                // killed below; Stop itself never throws (the destructor calls it).
                try {
                    Pump(Clock::now() + std::chrono::milliseconds(10), 0);
                } catch (const std::exception& e) {
                    // Why it is killed before its grace is up, for whoever reads Tail().
                    NoteInTail("(rgbdbench stopped waiting for it to exit: it ", e.what(), ")");
                    break;
                }
            } else {
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
        }
        if (!reaped_) {
            kill(-pid_, SIGKILL);
            kill(pid_, SIGKILL);
            while (waitpid(pid_, &wait_status_, 0) < 0 && errno == EINTR) {
            }
            reaped_ = true;
        }
    }
    kill(-pid_, SIGKILL);  // whatever it started and left behind in its group
    // What it wrote between the last read and its end, and a last line without a newline.
    ReadLastWords(true);
    try {
        for (const bool is_stdout : {false, true}) {
            std::string rest = Lines(is_stdout).TakeRest();
            rest.resize(std::min(rest.size(), kTailLineLength + 1));  // the tail cuts it anyway
            if (!rest.empty()) NoteInTail(is_stdout ? "stdout: " : "", rest);
        }
    } catch (const std::exception&) {  // out of memory: the tail goes without them
    }
    for (int* fd : {&stdout_fd_, &stderr_fd_})
        if (*fd >= 0) {
            close(*fd);
            *fd = -1;
        }
    pid_ = -1;
}

}  // namespace rgbdbench::trax
