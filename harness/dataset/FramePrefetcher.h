// Read-ahead: a background thread decodes the next frames while the tracker works, so that
// trackers never wait on PNG decoding and a sequence is never held whole in memory.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "harness/dataset/Frame.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

class FramePrefetcher {
public:
    // Decodes frames 0 .. frame_count-1 in order, at most read_ahead frames ahead of Next().
    FramePrefetcher(const Sequence& sequence, int frame_count, int read_ahead = 8);
    ~FramePrefetcher();
    FramePrefetcher(const FramePrefetcher&) = delete;
    FramePrefetcher& operator=(const FramePrefetcher&) = delete;

    // The next frame in order; rethrows the loader's Error when that frame could not be decoded.
    Frame Next();

private:
    void Run();

    const Sequence& sequence_;
    const int frame_count_;
    const size_t read_ahead_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Frame> ready_;
    std::exception_ptr error_;
    bool stop_ = false;
    int delivered_ = 0;
    std::thread worker_;
};

}  // namespace rgbdbench::harness
