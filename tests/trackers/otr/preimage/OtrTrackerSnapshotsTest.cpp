// View-specific snapshots inside the tracker (OTR): on a rendered box turning about its
// vertical axis the pre-image's aspect ratio falls, and every fall of more than tau_rho stores
// a snapshot; OTR-VS stores none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>

#include "OtrTracker.h"
#include "RenderedObject.h"
#include "TrackDiagnostics.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;
using otr::testing::Diagnostic;

constexpr int kFrames = 45;

// 25 deg -> 115 deg of yaw: from the 20 cm face towards the 10 cm one and round the corner.
Eigen::Isometry3f Turn(int i) {
    return PoseAt(-0.05f + 0.002f * i, 0.01f, 0.9f, 25.0f + 2.0f * i, 20.0f);
}

struct TurnRun {
    float first_aspect = 0, last_aspect = 0;
    float reference_aspect = 0;  // rho_0 after Init
    int present = 0;
    double last_snapshot_count = -1;  // the diagnostic; -1 when not reported
    std::vector<float> snapshot_aspects;
};

TurnRun TrackTheTurn(const std::string& parameters) {
    TurnRun run;
    otr::OtrTracker tracker(parameters);
    const auto box = TexturedBox();
    RenderedView view = Render(box, Turn(0));
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    run.first_aspect = tracker.LastPreimage().aspect_ratio;
    run.reference_aspect = tracker.Snapshots().ReferenceAspect();
    for (int i = 1; i <= kFrames; ++i) {
        view = Render(box, Turn(i));
        const TrackResult r = tracker.Update(FrameOf(view, i));
        run.present += r.present ? 1 : 0;
        for (const auto& [name, value] : r.diagnostics)
            if (name == "snapshot_count") run.last_snapshot_count = value;
    }
    run.last_aspect = tracker.LastPreimage().aspect_ratio;
    for (size_t s = 0; s < tracker.Snapshots().Size(); ++s)
        run.snapshot_aspects.push_back(tracker.Snapshots()[s].aspect);
    return run;
}

// The tests of what a snapshot does keep views from the first frames (snapshot_min_history_frames
// 0): their views, or their losses, come before the presence history is full. The wait has its
// own test.
constexpr const char* kNoWait = R"("snapshot_min_history_frames": 0)";

TEST(OtrTrackerSnapshots, ATurningBoxStoresSnapshotsOnceItsAspectMovesBeyondTauRho) {
    const TurnRun otr = TrackTheTurn(std::string("{") + kNoWait + "}");
    EXPECT_GE(otr.present, kFrames - 2);
    ASSERT_GT(std::abs(otr.last_aspect - otr.first_aspect), 0.2f) << "the turn is too small";
    ASSERT_GE(otr.snapshot_aspects.size(), 1u);
    EXPECT_EQ(otr.last_snapshot_count, static_cast<double>(otr.snapshot_aspects.size()));
    // The first snapshot was stored when rho_t had left rho_0 (the initial box's aspect, the
    // authors' rule and the default) by more than tau_rho = 0.2, and not much later (the
    // aspect moves ~0.02 per frame).
    EXPECT_GT(std::abs(otr.snapshot_aspects[0] - otr.reference_aspect), 0.2f);
    EXPECT_LT(std::abs(otr.snapshot_aspects[0] - otr.reference_aspect), 0.3f);
}

TEST(OtrTrackerSnapshots, TheAuthorsMeasureTheFirstSnapshotFromTheInitialBox) {
    const auto box = TexturedBox();
    const RenderedView view = Render(box, Turn(0));
    const RgbdbenchBox b = BoxOf(view.mask);
    otr::OtrTracker ours("{\"snapshot_initial_aspect\": \"projection\"}"), theirs("{}");
    ours.Init(FrameOf(view, 0), b);
    theirs.Init(FrameOf(view, 0), b);
    EXPECT_FLOAT_EQ(theirs.Snapshots().ReferenceAspect(), static_cast<float>(b.w / b.h));
    EXPECT_FLOAT_EQ(ours.Snapshots().ReferenceAspect(), ours.LastPreimage().aspect_ratio);
    // The projection's box is not the initial box: the two rules start from different rho_0.
    EXPECT_NE(ours.Snapshots().ReferenceAspect(), theirs.Snapshots().ReferenceAspect());
}

TEST(OtrTrackerSnapshots, BeforeUpdateStoresTheFilterThatHadNotLearntTheView) {
    // The first snapshot of the turn is, bit for bit, the filter after the previous frame
    // (snapshot_before_update, the authors') or after its own frame's update (ours).
    for (const bool before : {false, true}) {
        SCOPED_TRACE(before ? "before the update" : "after the update");
        otr::OtrTracker tracker(std::string("{\"snapshot_before_update\": ") +
                                (before ? "true" : "false") + "}");
        const auto box = TexturedBox();
        RenderedView view = Render(box, Turn(0));
        tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
        otr::FilterModel previous = tracker.CurrentFilter().Clone();
        bool stored = false;
        for (int i = 1; i <= kFrames && !stored; ++i) {
            view = Render(box, Turn(i));
            tracker.Update(FrameOf(view, i));
            if (tracker.Snapshots().Size() == 1) {
                stored = true;
                const otr::FilterModel& expected = before ? previous : tracker.CurrentFilter();
                const otr::FilterModel& got = tracker.Snapshots()[0].model;
                ASSERT_EQ(got.spectra.size(), expected.spectra.size());
                for (size_t d = 0; d < got.spectra.size(); ++d)
                    EXPECT_EQ(cv::norm(got.spectra[d], expected.spectra[d], cv::NORM_INF), 0.0)
                        << "channel " << d << ", frame " << i;
                EXPECT_EQ(got.weights, expected.weights);
                // ... and it is not the other one: this frame's update changed the filter.
                const otr::FilterModel& other = before ? tracker.CurrentFilter() : previous;
                EXPECT_GT(cv::norm(got.spectra[0], other.spectra[0], cv::NORM_INF), 0.0);
            }
            previous = tracker.CurrentFilter().Clone();
        }
        EXPECT_TRUE(stored) << "the turn stored no snapshot";
    }
}

// The frame the first snapshot of the turn is stored (-1: none in kFrames).
int FirstSnapshotFrame(const std::string& parameters) {
    otr::OtrTracker tracker(parameters);
    const auto box = TexturedBox();
    RenderedView view = Render(box, Turn(0));
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    for (int i = 1; i <= kFrames; ++i) {
        view = Render(box, Turn(i));
        tracker.Update(FrameOf(view, i));
        if (tracker.Snapshots().Size() > 0) return i;
    }
    return -1;
}

TEST(OtrTrackerSnapshots, NoSnapshotIsKeptBeforeThePresenceHistoryIsLongEnough) {
    // A snapshot's typical peak is the presence history's mean when it is stored; a mean over a
    // frame or two would set the scale of every later q_t once the snapshot takes over.
    const int at_once = FirstSnapshotFrame(R"({"snapshot_min_history_frames": 0})");
    ASSERT_GT(at_once, 0);
    ASSERT_LT(at_once, 30) << "the turn stores its first view late: the test shows nothing";
    const int waiting = FirstSnapshotFrame(R"({"snapshot_min_history_frames": 30})");
    EXPECT_GE(waiting, 30) << "stored with a history of fewer than 30 frames";
    EXPECT_GT(waiting, 0) << "the view is still kept once the history is full";
    // A presence history shorter than the wait is waited for until it is full, not forever.
    const int short_history =
        FirstSnapshotFrame(R"({"snapshot_min_history_frames": 30, "presence_history_frames": 10})");
    EXPECT_GE(short_history, 10);
    EXPECT_GT(short_history, 0) << "a 10-frame history never let a snapshot be kept";
}

TEST(OtrTrackerSnapshots, OtrVsStoresNone) {
    const TurnRun vs = TrackTheTurn(R"({"view_specific": false})");
    EXPECT_TRUE(vs.snapshot_aspects.empty());
    EXPECT_EQ(vs.last_snapshot_count, -1) << "no snapshot diagnostics without view_specific";
}

bool CentreInside(const RgbdbenchBox& box, const RgbdbenchBox& in) {
    const double x = box.x + box.w / 2, y = box.y + box.h / 2;
    return x >= in.x && x <= in.x + in.w && y >= in.y && y <= in.y + in.h;
}

// A small box, 1.6 m away, crossing the image fast (~18 px per frame) while it turns by 6 deg
// per frame, then gone (the wall only).
Eigen::Isometry3f FastTurn(int i) {
    return PoseAt(-0.45f + 0.05f * static_cast<float>(i), 0.02f * std::sin(0.3f * i), 1.6f,
                  10.0f + 6.0f * static_cast<float>(i), 25.0f);
}

TEST(OtrTrackerSnapshots, SnapshotsDoNotKeepAFastTurningTargetPresentOnceItIsGone) {
    constexpr int kTracked = 14, kGone = 30;
    const auto box = TexturedBox();
    // rho_0 from the first projection and rho_t from the min-max box: with the initial box's
    // aspect or the 'ratio' fit (the defaults) this turn stores no snapshot in its 14 frames, and
    // the property needs some. (The snapshot at the loss, a default, is on.)
    otr::OtrTracker tracker(
        std::string(
            R"({"snapshot_initial_aspect": "projection", "projection_ratio_aspect_fit": false, )") +
        kNoWait + "}");
    RenderedView view = Render(box, FastTurn(0));
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    int tracked = 0, present_after = 0;
    double snapshots = 0;
    for (int i = 1; i <= kTracked + kGone; ++i) {
        const bool gone = i > kTracked;
        view = Render(gone ? nullptr : box, FastTurn(i));
        const TrackResult r = tracker.Update(FrameOf(view, i));
        if (!gone) {
            tracked += r.present && CentreInside(r.box, BoxOf(view.mask)) ? 1 : 0;
            snapshots = Diagnostic(r, "snapshot_count");
        } else if (i > kTracked + 2) {
            present_after += r.present ? 1 : 0;
        }
    }
    // (The box keeps its first size while the target turns, so the centre leaves the target's
    // box on the last frames: issue 12 part 2.)
    ASSERT_GE(tracked, kTracked / 2) << "the fast turn itself must be tracked";
    ASSERT_GE(snapshots, 1) << "the turn must store snapshots";
    EXPECT_EQ(present_after, 0) << "of " << kGone - 2 << " frames after it vanished";
}

TEST(OtrTrackerSnapshots, TheSnapshotThatTakesOverIsReportedOnItsFrame) {
    // The turn, then back again to the first view: on the way back the earlier views' snapshots
    // answer best and take over. snapshot_adopted names the one that did (its index in the set
    // before the frame), while tracked only on the frames the snapshots are evaluated, and -1
    // elsewhere. A take-over keeps the filter it replaces in the set, so on each such frame the
    // set holds, bit for bit, the filter that was current before it.
    constexpr int kInterval = 5;
    struct Run {
        int adoptions = 0, off_schedule = 0, out_of_range = 0, replaced_not_kept = 0;
    };
    const auto same = [](const otr::FilterModel& a, const otr::FilterModel& b) {
        if (a.weights != b.weights || a.spectra.size() != b.spectra.size()) return false;
        for (size_t d = 0; d < a.spectra.size(); ++d)
            if (cv::norm(a.spectra[d], b.spectra[d], cv::NORM_INF) != 0) return false;
        return true;
    };
    auto run = [&](const std::string& parameters) {
        Run out;
        otr::OtrTracker tracker(parameters);
        const auto box = TexturedBox();
        RenderedView view = Render(box, Turn(0));
        tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
        for (int i = 1; i <= 2 * kFrames; ++i) {
            view = Render(box, Turn(i <= kFrames ? i : 2 * kFrames - i));
            const double before = static_cast<double>(tracker.Snapshots().Size());
            const otr::FilterModel current = tracker.CurrentFilter().Clone();
            const TrackResult r = tracker.Update(FrameOf(view, i));
            const double adopted = Diagnostic(r, "snapshot_adopted");
            if (adopted < 0) continue;
            ++out.adoptions;
            out.off_schedule += i % kInterval != 0 ? 1 : 0;
            out.out_of_range += adopted != std::floor(adopted) || adopted >= before ? 1 : 0;
            bool kept = false;
            for (size_t k = 0; k < tracker.Snapshots().Size(); ++k)
                kept = kept || same(tracker.Snapshots()[k].model, current);
            out.replaced_not_kept += kept ? 0 : 1;
        }
        return out;
    };
    const Run evaluated = run(std::string("{") + kNoWait + "}");
    EXPECT_GE(evaluated.adoptions, 1) << "the way back must bring an earlier view's filter back";
    EXPECT_EQ(evaluated.off_schedule, 0);
    EXPECT_EQ(evaluated.out_of_range, 0);
    EXPECT_EQ(evaluated.replaced_not_kept, 0) << "a reported take-over that did not happen";
    const Run never =
        run(std::string(R"({"snapshot_evaluation_interval_frames": 1000, )") + kNoWait + "}");
    EXPECT_EQ(never.adoptions, 0) << "no evaluation, no take-over";
}

TEST(OtrTrackerSnapshots, TheAuthorsKeepTheFilterTheTargetWasLostWith) {
    // snapshot_at_loss (the default): the frame a tracked box vanishes, the current filter joins
    // the set, a bit-for-bit copy (nothing learns while lost), once; without it the set does not
    // change.
    constexpr int kTracked = 20, kGone = 8;
    const auto box = TexturedBox();
    struct Run {
        std::vector<double> counts;  // snapshot_count per frame
        bool last_is_current = false;
        int present_after = 0;
    };
    auto run = [&](const std::string& parameters) {
        Run out;
        otr::OtrTracker tracker(parameters);
        RenderedView view = Render(box, Turn(0));
        tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
        for (int i = 1; i <= kTracked + kGone; ++i) {
            view = Render(i > kTracked ? nullptr : box, Turn(i));
            const TrackResult r = tracker.Update(FrameOf(view, i));
            out.counts.push_back(Diagnostic(r, "snapshot_count"));
            if (i > kTracked + 2) out.present_after += r.present ? 1 : 0;
        }
        const otr::ViewSnapshots& set = tracker.Snapshots();
        if (set.Size() > 0) {
            const otr::FilterModel& last = set[set.Size() - 1].model;
            const otr::FilterModel& current = tracker.CurrentFilter();
            out.last_is_current = last.weights == current.weights;
            for (size_t d = 0; d < last.spectra.size(); ++d)
                out.last_is_current =
                    out.last_is_current &&
                    cv::norm(last.spectra[d], current.spectra[d], cv::NORM_INF) == 0;
        }
        return out;
    };
    const Run ours = run(std::string(R"({"snapshot_at_loss": false, )") + kNoWait + "}"),
              theirs = run(std::string("{") + kNoWait + "}");
    ASSERT_EQ(ours.present_after, 0) << "the vanished box must be lost";
    ASSERT_EQ(theirs.present_after, 0);
    for (int i = 0; i < kTracked; ++i) ASSERT_EQ(theirs.counts[i], ours.counts[i]) << i;
    EXPECT_EQ(ours.counts.back(), ours.counts[kTracked - 1]);
    EXPECT_EQ(theirs.counts.back(), theirs.counts[kTracked - 1] + 1);
    EXPECT_TRUE(theirs.last_is_current);
    // With the default wait (30 frames of presence history) a loss after 20 frames keeps
    // nothing: the filter's typical peak is not known yet.
    const Run waiting = run("{}");
    ASSERT_EQ(waiting.present_after, 0);
    EXPECT_EQ(waiting.counts.back(), waiting.counts[kTracked - 1]);
    EXPECT_EQ(waiting.counts.back(), 0);
}

}  // namespace
}  // namespace rgbdbench::preimage
