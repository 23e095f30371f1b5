#include "harness/run/IsolatedJob.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <thread>

#include "harness/common/Error.h"
#include "harness/common/Pipe.h"
#include "harness/run/ChildFailure.h"
#include "harness/run/JobRunner.h"

extern char** environ;

namespace rgbdbench::harness {

namespace {

using Clock = std::chrono::steady_clock;

// How long the child's stderr is still read after the child has ended.
constexpr std::chrono::milliseconds kStderrDrain{200};

// Cuts a byte stream into lines (without the newline).
class LineSplitter {
public:
    template <typename OnLine>
    void Feed(const char* bytes, size_t size, OnLine&& on_line) {
        pending_.append(bytes, size);
        size_t start = 0;
        for (size_t end; (end = pending_.find('\n', start)) != std::string::npos; start = end + 1)
            on_line(pending_.substr(start, end - start));
        pending_.erase(0, start);
    }
    template <typename OnLine>
    void Finish(OnLine&& on_line) {
        if (!pending_.empty()) on_line(pending_);
        pending_.clear();
    }

private:
    std::string pending_;
};

std::string Trimmed(const std::string& line) {
    const size_t begin = line.find_first_not_of(" \t\r");
    if (begin == std::string::npos) return "";
    return line.substr(begin, line.find_last_not_of(" \t\r") - begin + 1);
}

// Starts the child with its stderr and progress descriptors on the pipes' write ends. Returns
// the pid, or throws Error.
pid_t SpawnChild(const IsolationOptions& options, const std::vector<std::string>& arguments,
                 const Pipe& progress, const Pipe& errors) {
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    // dup2 clears close-on-exec on the copies, so the child keeps exactly these two.
    posix_spawn_file_actions_adddup2(&actions, errors.write, STDERR_FILENO);
    posix_spawn_file_actions_adddup2(&actions, progress.write, kChildProgressFd);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    for (int signal : {SIGPIPE, SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&defaults, signal);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    // Its own process group (id = its pid), so that what the tracker starts can be ended with it.
    posix_spawnattr_setpgroup(&attributes, 0);
    posix_spawnattr_setflags(
        &attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
    pid_t pid = -1;
    const int failed =
        posix_spawn(&pid, options.executable.c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    if (failed != 0)
        throw Error("could not start the job's process (" + options.executable.string() +
                    "): " + ErrnoText(failed));
    return pid;
}

// The job's process has ended (not yet reaped): ends every process left in its group (what the
// tracker started and left running), then reaps the job's process. Returns its wait status.
int EndProcessGroup(pid_t pid) {
    kill(-pid, SIGKILL);  // ESRCH when nothing but the zombie is left: nothing to end
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

}  // namespace

IsolatedJobOutcome RunJobIsolated(const Job& job, int position, const IsolationOptions& options,
                                  const ResultStore& store, const std::function<void()>& on_frame,
                                  const std::function<void(const std::string&)>& on_child_line) {
    IsolatedJobOutcome outcome;
    auto fail = [&](const std::string& reason) {
        outcome.result = JobResultFor(job);
        outcome.result.ok = false;
        outcome.result.error = reason;
        outcome.stored_by_child = false;
        return outcome;
    };
    std::vector<std::string> arguments = options.command;
    for (const std::string& a :
         {std::string("--position"), std::to_string(position), std::string("--key"), job.key,
          std::string("--parent"), std::to_string(getpid())})
        arguments.push_back(a);

    pid_t pid = -1;
    std::unique_ptr<Pipe> progress, errors;
    try {
        progress = std::make_unique<Pipe>();
        errors = std::make_unique<Pipe>();
        pid = SpawnChild(options, arguments, *progress, *errors);
    } catch (const Error& e) {
        return fail(e.what());
    }
    progress->CloseWrite();
    errors->CloseWrite();

    ChildEnd end;
    end.frame_count = job.sequence->FrameCount();
    bool stored = false;
    auto last_news = Clock::now();
    // The allowance for what the child does next, in seconds; <= 0: none.
    auto limit = [&] {
        if (options.frame_timeout_s <= 0) return 0.0;
        return end.started ? options.frame_timeout_s
                           : std::max(options.frame_timeout_s, options.startup_timeout_s);
    };
    auto overdue = [&] {
        const double allowed = limit();
        return allowed > 0 &&
               std::chrono::duration<double>(Clock::now() - last_news).count() >= allowed;
    };
    LineSplitter progress_lines, error_lines;
    auto on_progress = [&](const std::string& line) {
        if (line == "ready") {
            end.started = true;
        } else if (line.rfind("frame ", 0) == 0) {
            end.frames_done = std::atoi(line.c_str() + 6) + 1;
            if (on_frame) on_frame();
        } else if (line == "stored") {
            stored = true;
        } else {
            return;  // not ours: ignored, and it does not count as progress
        }
        last_news = Clock::now();
    };
    auto on_error = [&](const std::string& line) {
        const std::string trimmed = Trimmed(line);
        if (!trimmed.empty()) end.last_error_line = trimmed;
        if (on_child_line) on_child_line(line);
    };

    pollfd fds[2] = {{progress->read, POLLIN, 0}, {errors->read, POLLIN, 0}};
    std::optional<Clock::time_point> progress_closed;
    while (fds[0].fd >= 0 || fds[1].fd >= 0) {
        int timeout_ms = -1;
        if (const double allowed = limit(); allowed > 0) {
            const double left =
                allowed - std::chrono::duration<double>(Clock::now() - last_news).count();
            if (left <= 0) break;
            timeout_ms = static_cast<int>(std::ceil(left * 1000));
        }
        if (progress_closed) {
            // The child has ended (its progress descriptor closes only with it); stderr may be
            // held open by a process the tracker started, so read what is left for a moment
            // only, rather than until that process ends.
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                                  *progress_closed + kStderrDrain - Clock::now())
                                  .count();
            if (left <= 0) break;
            timeout_ms = timeout_ms < 0 ? static_cast<int>(left)
                                        : std::min(timeout_ms, static_cast<int>(left));
        }
        const int ready = poll(fds, 2, timeout_ms);
        if (ready < 0 && errno != EINTR) break;
        for (int k = 0; k < 2 && ready > 0; ++k) {
            if (fds[k].fd < 0 || fds[k].revents == 0) continue;
            char buffer[4096];
            const ssize_t n = read(fds[k].fd, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                fds[k].fd = -1;  // end of file: the child (and anything it started) closed it
                if (k == 0) progress_closed = Clock::now();
                continue;
            }
            if (k == 0) progress_lines.Feed(buffer, static_cast<size_t>(n), on_progress);
            else error_lines.Feed(buffer, static_cast<size_t>(n), on_error);
        }
    }
    progress_lines.Finish(on_progress);
    error_lines.Finish(on_error);

    // Both pipes closed (the child is ending) or the time is up. The wait is bounded as well, for
    // a child that closed its descriptors and went on running. The child is not reaped before
    // its process group is ended (EndProcessGroup): until then its pid, and so the group's id,
    // cannot be taken by another process.
    while (true) {
        siginfo_t info{};
        const int waited = waitid(P_PID, static_cast<id_t>(pid), &info,
                                  WEXITED | WNOWAIT | (end.killed_for_time ? 0 : WNOHANG));
        if (waited == 0 && info.si_pid == pid) break;
        if (waited < 0 && errno != EINTR) {
            EndProcessGroup(pid);
            return fail("waitid: " + ErrnoText(errno));
        }
        if (end.killed_for_time) continue;  // interrupted; SIGKILL cannot be ignored
        if (overdue()) {
            end.time_limit_s = limit();
            end.killed_for_time = true;
            kill(-pid, SIGKILL);  // the child and whatever it started
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }
    const int status = EndProcessGroup(pid);
    // Killed by us only if it had not ended on its own first.
    if (end.killed_for_time && !(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL))
        end.killed_for_time = false;
    end.wait_status = status;

    const std::string reason = DescribeChildFailure(end);
    if (!reason.empty()) return fail(reason);
    if (!stored) return fail("the job's process exited without storing its result");
    std::string problem;
    std::optional<JobResult> result = store.ReadJob(job.result_path, &problem);
    if (!result)
        return fail("the job's process said it stored its result, but " +
                    (problem.empty() ? job.result_path.string() + " is missing" : problem));
    if (result->job_key != job.key)
        return fail(job.result_path.string() + " holds job " + result->job_key + ", not " +
                    job.key + " (the job's process and this run planned the job differently)");
    outcome.result = std::move(*result);
    outcome.stored_by_child = true;
    return outcome;
}

ChildProgress::ChildProgress() {
    struct stat info {};
    if (fstat(kChildProgressFd, &info) != 0 || !S_ISFIFO(info.st_mode))
        throw Error("run-job is the child process of `rgbdbench run --isolate` and reports on "
                    "descriptor " +
                    std::to_string(kChildProgressFd) +
                    ", which is not a pipe here: use `rgbdbench run --isolate`");
    // Anything the tracker starts must not hold the parent's pipe open.
    fcntl(kChildProgressFd, F_SETFD, FD_CLOEXEC);
}

void ChildProgress::Ready() const { Send("ready"); }
void ChildProgress::FrameDone(int index) const { Send("frame " + std::to_string(index)); }
void ChildProgress::Stored() const { Send("stored"); }

void ChildProgress::Send(const std::string& line) const {
    const std::string text = line + "\n";  // well under PIPE_BUF: one atomic write
    for (size_t sent = 0; sent < text.size();) {
        const ssize_t n = write(kChildProgressFd, text.data() + sent, text.size() - sent);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Error("progress pipe to the parent: " + ErrnoText(errno));
        sent += static_cast<size_t>(n);
    }
}

}  // namespace rgbdbench::harness
