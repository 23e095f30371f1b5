#include "Fft.h"

#include <fftw3.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace rgbdbench::otr {

namespace {

// FFTW's planner (plan creation and destruction) is not thread-safe; execution is.
std::mutex& PlannerMutex() {
    static std::mutex mutex;
    return mutex;
}

enum class Direction { kForward, kInverse };

// One size's plan with the buffers it was made for (and always runs on).
class Plan {
public:
    Plan(int rows, int cols, Direction direction)
        : rows_(rows), cols_(cols), half_cols_(cols / 2 + 1), direction_(direction) {
        const size_t n = static_cast<size_t>(rows) * static_cast<size_t>(cols);
        const size_t half = static_cast<size_t>(rows) * static_cast<size_t>(half_cols_);
        real_ = fftwf_alloc_real(n);
        half_ = fftwf_alloc_complex(half);
        if (real_ == nullptr || half_ == nullptr) {
            Free();
            throw std::bad_alloc();
        }
        {
            std::lock_guard<std::mutex> lock(PlannerMutex());
            plan_ = direction == Direction::kForward
                        ? fftwf_plan_dft_r2c_2d(rows, cols, real_, half_, FFTW_ESTIMATE)
                        : fftwf_plan_dft_c2r_2d(rows, cols, half_, real_, FFTW_ESTIMATE);
        }
        if (plan_ == nullptr) {
            Free();
            throw std::runtime_error("Fft: FFTW could not plan a " + std::to_string(rows) + " x " +
                                     std::to_string(cols) + " transform");
        }
    }
    ~Plan() { Free(); }
    Plan(const Plan&) = delete;
    Plan& operator=(const Plan&) = delete;

    bool Is(int rows, int cols, Direction direction) const {
        return rows == rows_ && cols == cols_ && direction == direction_;
    }
    int HalfCols() const { return half_cols_; }
    float* Real() { return real_; }
    fftwf_complex* Half() { return half_; }
    void Execute() { fftwf_execute(plan_); }
    uint64_t last_use = 0;

private:
    void Free() {
        if (plan_ != nullptr) {
            std::lock_guard<std::mutex> lock(PlannerMutex());
            fftwf_destroy_plan(plan_);
            plan_ = nullptr;
        }
        fftwf_free(real_);
        fftwf_free(half_);
        real_ = nullptr;
        half_ = nullptr;
    }

    int rows_, cols_, half_cols_;
    Direction direction_;
    float* real_ = nullptr;
    fftwf_complex* half_ = nullptr;
    fftwf_plan plan_ = nullptr;
};

// The calling thread's plans: the most recently used few (a growing re-detection region asks
// for a new size on every lost frame; the template's sizes stay in use).
Plan& PlanFor(int rows, int cols, Direction direction) {
    constexpr size_t kKept = 12;
    thread_local std::vector<std::unique_ptr<Plan>> plans;
    thread_local uint64_t clock = 0;
    ++clock;
    for (auto& p : plans)
        if (p->Is(rows, cols, direction)) {
            p->last_use = clock;
            return *p;
        }
    if (plans.size() >= kKept) {
        size_t oldest = 0;
        for (size_t i = 1; i < plans.size(); ++i)
            if (plans[i]->last_use < plans[oldest]->last_use) oldest = i;
        plans.erase(plans.begin() + static_cast<std::ptrdiff_t>(oldest));
    }
    plans.push_back(std::make_unique<Plan>(rows, cols, direction));
    plans.back()->last_use = clock;
    return *plans.back();
}

}  // namespace

cv::Mat Fft(const cv::Mat& real) {
    if (real.empty() || real.type() != CV_32F || real.dims != 2)
        throw std::invalid_argument("Fft: a non-empty 2-D CV_32F map is required");
    const int rows = real.rows, cols = real.cols;
    Plan& plan = PlanFor(rows, cols, Direction::kForward);
    for (int y = 0; y < rows; ++y) {
        const float* in = real.ptr<float>(y);
        std::copy(in, in + cols, plan.Real() + static_cast<size_t>(y) * cols);
    }
    plan.Execute();
    const int half_cols = plan.HalfCols();
    const fftwf_complex* half = plan.Half();
    cv::Mat spectrum(rows, cols, CV_32FC2);
    for (int y = 0; y < rows; ++y) {
        cv::Vec2f* out = spectrum.ptr<cv::Vec2f>(y);
        const fftwf_complex* row = half + static_cast<size_t>(y) * half_cols;
        for (int x = 0; x < half_cols; ++x) out[x] = cv::Vec2f(row[x][0], row[x][1]);
        // X(y, x) = conj(X(-y, -x)) for the columns FFTW leaves out.
        const fftwf_complex* mirror = half + static_cast<size_t>((rows - y) % rows) * half_cols;
        for (int x = half_cols; x < cols; ++x)
            out[x] = cv::Vec2f(mirror[cols - x][0], -mirror[cols - x][1]);
    }
    return spectrum;
}

std::vector<cv::Mat> Fft(const std::vector<cv::Mat>& real) {
    std::vector<cv::Mat> out(real.size());
    for (size_t i = 0; i < real.size(); ++i) out[i] = Fft(real[i]);
    return out;
}

cv::Mat InverseFftReal(const cv::Mat& spectrum) {
    if (spectrum.empty() || spectrum.type() != CV_32FC2 || spectrum.dims != 2)
        throw std::invalid_argument(
            "InverseFftReal: a non-empty 2-D CV_32FC2 spectrum is required");
    const int rows = spectrum.rows, cols = spectrum.cols;
    Plan& plan = PlanFor(rows, cols, Direction::kInverse);
    const int half_cols = plan.HalfCols();
    fftwf_complex* half = plan.Half();
    // FFTW's complex-to-real transform overwrites its input: it gets a copy of the half it reads.
    for (int y = 0; y < rows; ++y) {
        const cv::Vec2f* in = spectrum.ptr<cv::Vec2f>(y);
        fftwf_complex* row = half + static_cast<size_t>(y) * half_cols;
        for (int x = 0; x < half_cols; ++x) {
            row[x][0] = in[x][0];
            row[x][1] = in[x][1];
        }
    }
    plan.Execute();
    cv::Mat real(rows, cols, CV_32F);
    const float scale = 1.0f / static_cast<float>(static_cast<double>(rows) * cols);
    const float* r = plan.Real();
    for (int y = 0; y < rows; ++y) {
        float* out = real.ptr<float>(y);
        const float* in = r + static_cast<size_t>(y) * cols;
        for (int x = 0; x < cols; ++x) out[x] = in[x] * scale;
    }
    return real;
}

}  // namespace rgbdbench::otr
