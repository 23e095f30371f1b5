// A pipe whose two ends are closed on exec and closed again by the destructor: for talking to a
// child process (an isolated job, a TraX tracker). Header-only, so that a plugin can use it.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

// Both ends close-on-exec: a child started by another thread at the same moment must not
// inherit them, or this pipe would not see end-of-file when its own child dies. (dup2 onto a
// child's 0, 1 or 2 clears the flag on the copy only.)
struct Pipe {
    int read = -1;
    int write = -1;
    // Throws Error when the system has no descriptors left.
    Pipe() {
        int fds[2];
        if (pipe2(fds, O_CLOEXEC) != 0) throw Error("pipe2: " + ErrnoText(errno));
        read = fds[0];
        write = fds[1];
    }
    ~Pipe() {
        CloseRead();
        CloseWrite();
    }
    Pipe(const Pipe&) = delete;
    Pipe& operator=(const Pipe&) = delete;
    void CloseRead() {
        if (read >= 0) close(read);
        read = -1;
    }
    void CloseWrite() {
        if (write >= 0) close(write);
        write = -1;
    }
    // Hands an end over: the caller closes it.
    int TakeRead() {
        const int fd = read;
        read = -1;
        return fd;
    }
    int TakeWrite() {
        const int fd = write;
        write = -1;
        return fd;
    }
};

}  // namespace rgbdbench::harness
