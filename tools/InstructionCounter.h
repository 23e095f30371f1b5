// Instructions retired by this thread (Linux perf_event_open): a per-frame cost that neither the
// machine's load nor its clock speed changes, for measurements on a shared machine. Available()
// is false where the kernel refuses the counter (perf_event_paranoid, containers); Read() is then 0.
#pragma once

#include <linux/perf_event.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <cstdint>
#include <cstring>

namespace rgbdbench::tools {

class InstructionCounter {
public:
    InstructionCounter() {
        perf_event_attr attr;
        std::memset(&attr, 0, sizeof(attr));
        attr.type = PERF_TYPE_HARDWARE;
        attr.size = sizeof(attr);
        attr.config = PERF_COUNT_HW_INSTRUCTIONS;
        attr.exclude_kernel = 1;
        attr.exclude_hv = 1;
        fd_ = static_cast<int>(syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0));
        if (fd_ >= 0) ioctl(fd_, PERF_EVENT_IOC_ENABLE, 0);
    }
    ~InstructionCounter() {
        if (fd_ >= 0) close(fd_);
    }
    InstructionCounter(const InstructionCounter&) = delete;
    InstructionCounter& operator=(const InstructionCounter&) = delete;

    bool Available() const { return fd_ >= 0; }
    // Instructions since the counter was made.
    uint64_t Read() const {
        uint64_t count = 0;
        if (fd_ < 0 || read(fd_, &count, sizeof(count)) != static_cast<ssize_t>(sizeof(count)))
            return 0;
        return count;
    }

private:
    int fd_ = -1;
};

}  // namespace rgbdbench::tools
