#include "harness/dataset/FramePrefetcher.h"

#include "harness/common/Error.h"
#include "harness/dataset/FrameLoader.h"

namespace rgbdbench::harness {

FramePrefetcher::FramePrefetcher(const Sequence& sequence, int frame_count, int read_ahead)
    : sequence_(sequence),
      frame_count_(frame_count),
      read_ahead_(static_cast<size_t>(read_ahead < 1 ? 1 : read_ahead)),
      worker_([this] { Run(); }) {}

FramePrefetcher::~FramePrefetcher() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    changed_.notify_all();
    worker_.join();
}

void FramePrefetcher::Run() {
    FrameLoader loader(sequence_);
    for (int i = 0; i < frame_count_; ++i) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [&] { return stop_ || ready_.size() < read_ahead_; });
            if (stop_) return;
        }
        try {
            Frame frame = loader.Load(i);
            std::lock_guard<std::mutex> lock(mutex_);
            ready_.push_back(std::move(frame));
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex_);
            error_ = std::current_exception();
            changed_.notify_all();
            return;
        }
        changed_.notify_all();
    }
}

Frame FramePrefetcher::Next() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (delivered_ >= frame_count_) throw Error(sequence_.name + ": read past the last frame");
    changed_.wait(lock, [&] { return !ready_.empty() || error_; });
    if (ready_.empty()) std::rethrow_exception(error_);
    Frame frame = std::move(ready_.front());
    ready_.pop_front();
    ++delivered_;
    changed_.notify_all();
    return frame;
}

}  // namespace rgbdbench::harness
