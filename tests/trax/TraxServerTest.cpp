// `rgbdbench trax-server` as a TraX client sees it (docs/protocol.rst, "Protocol messages and
// states"): the hello, initialize and frame in protocol version 4 and in the legacy form, every
// way a client can break the protocol (each answered by a quit whose trax.reason says what,
// and exit code 2), and failing trackers or images (quit with the reason, exit code 1).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "TestData.h"
#include "TrackerProcess.h"
#include "harness/trax/TraxImage.h"
#include "harness/trax/TraxRegion.h"

namespace rgbdbench::trax {
namespace {

namespace fs = std::filesystem;

class Server {
public:
    explicit Server(std::vector<std::string> extra = {}) {
        std::vector<std::string> argv = {RGBDBENCH_CLI, "--plugin-dir",    RGBDBENCH_PLUGIN_DIR,
                                         "trax-server", "--plugin",        "example",
                                         "--type",      "template_matcher"};
        argv.insert(argv.end(), extra.begin(), extra.end());
        process_ = std::make_unique<TrackerProcess>(TrackerCommand{argv, {}, {}});
        hello_ = Read();
    }
    TraxMessage Read() { return process_->ReadMessage(DeadlineIn(30), "a message"); }
    void Send(const std::string& line) {
        process_->Write(line + "\n", DeadlineIn(30), "a request");
    }
    // Sends line; the server must quit with a reason containing `reason` and exit with code.
    void ExpectQuit(const std::string& line, const std::string& reason, int code) {
        Send(line);
        const TraxMessage quit = Read();
        ASSERT_EQ(quit.type, TraxMessageType::kQuit) << FormatTraxMessage(quit);
        const std::string given = quit.Property("trax.reason").value_or("");
        EXPECT_NE(given.find(reason), std::string::npos) << given;
        EXPECT_EQ(ExitCode(), code);
    }
    int ExitCode() {
        const pid_t pid = process_->Pid();
        int status = 0;
        for (int i = 0; i < 3000 && waitpid(pid, &status, WNOHANG) == 0; ++i) usleep(10000);
        process_.reset();
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    const TraxMessage& Hello() const { return hello_; }
    std::string Tail() const { return process_ ? process_->Tail() : ""; }

private:
    std::unique_ptr<TrackerProcess> process_;
    TraxMessage hello_;
};

class TraxServerTest : public ::testing::Test {
protected:
    void SetUp() override {
        rgb_ = cv::Mat(60, 80, CV_8UC3);
        cv::randu(rgb_, 0, 255);
        depth_ = cv::Mat(60, 80, CV_16UC1, cv::Scalar(1500));
        cv::Mat bgr;
        cv::cvtColor(rgb_, bgr, cv::COLOR_RGB2BGR);
        cv::imwrite((dir_.Path() / "c.png").string(), bgr);
        cv::imwrite((dir_.Path() / "d.png").string(), depth_);
        cv::imwrite((dir_.Path() / "d8.png").string(), cv::Mat(60, 80, CV_8UC1, cv::Scalar(9)));
    }
    std::string Images() const {
        return "\"" + PathImage(dir_.Path() / "c.png") + "\" \"" +
               PathImage(dir_.Path() / "d.png") + "\"";
    }
    cv::Mat rgb_, depth_;
    testing::TemporaryFolder dir_{"trax-server"};
};

TEST_F(TraxServerTest, SaysHelloWithItsCapabilities) {
    Server server;
    const TraxMessage& hello = server.Hello();
    EXPECT_EQ(hello.type, TraxMessageType::kHello);
    EXPECT_TRUE(hello.arguments.empty());
    EXPECT_EQ(hello.Property("trax.version"), "4");
    EXPECT_EQ(hello.Property("trax.image"), "path;memory;buffer;");
    EXPECT_EQ(hello.Property("trax.region"), "rectangle;polygon;");
    EXPECT_EQ(hello.Property("trax.channels"), "color;depth;");
    EXPECT_EQ(hello.Property("trax.name"), "example/template_matcher");
    server.Send("@@TRAX:quit");
    EXPECT_EQ(server.ExitCode(), 0);
    Server colour_only({"--channels", "color"});
    EXPECT_EQ(colour_only.Hello().Property("trax.channels"), "color;");
}

TEST_F(TraxServerTest, TracksThroughVersion4AndLegacyInitializationsInEveryImageFormat) {
    Server server;
    server.Send("@@TRAX:initialize \"20,15,24,18\"");
    server.Send("@@TRAX:frame " + Images());
    TraxMessage state = server.Read();
    ASSERT_EQ(state.type, TraxMessageType::kState) << server.Tail();
    EXPECT_EQ(state.arguments, (std::vector<std::string>{"20,15,24,18"}));
    EXPECT_EQ(state.Property("confidence"), "1");
    // The same image as memory and buffer: the template is found where it was, NCC 1.
    for (const std::string& images :
         {"\"" + MemoryImage(rgb_) + "\" \"" + MemoryImage(depth_) + "\"",
          "\"" + BufferImage(rgb_) + "\" \"" + BufferImage(depth_) + "\"", Images()}) {
        server.Send("@@TRAX:frame " + images);
        state = server.Read();
        ASSERT_EQ(state.type, TraxMessageType::kState) << server.Tail();
        EXPECT_EQ(state.arguments[0], "20,15,24,18");
        EXPECT_GT(std::stod(state.Property("confidence").value_or("0")), 0.9999);  // NCC, in floats
        EXPECT_EQ(state.Property("centre_depth_mm"), "1500");  // a diagnostic as a property
    }
    // Re-initialization, version 4 (an empty initialize drops the object), with a polygon.
    server.Send("@@TRAX:initialize");
    server.Send("@@TRAX:initialize \"30,10,50,10,50,30,30,30\"");
    server.Send("@@TRAX:frame " + Images());
    EXPECT_EQ(server.Read().arguments[0], "30,10,20,20");
    // The legacy form (versions 1-3): images, then the region, in the initialize.
    server.Send("@@TRAX:initialize " + Images() + " \"5,5,10,10\"");
    EXPECT_EQ(server.Read().arguments[0], "5,5,10,10");
    server.Send("@@TRAX:quit");
    EXPECT_EQ(server.ExitCode(), 0);
}

TEST_F(TraxServerTest, EveryProtocolBreakEndsTheSessionWithAReason) {
    const std::string memory_depth = "\"" + MemoryImage(depth_) + "\"";
    const std::vector<std::pair<std::string, std::string>> breaks = {
        {"@@TRAX:frame " + Images(), "frame before initialize"},
        {"@@TRAX:hello", "a client does not send hello messages"},
        {"@@TRAX:state \"1,2,3,4\"", "a client does not send state messages"},
        {"@@TRAX:dance", "unknown TraX message 'dance'"},
        {"@@TRAX:initialize \"1,2,3,4", "a quoted argument is not closed"},
        {"@@TRAX:initialize \"1,2\" \"3\"", "initialize with 2 arguments"},
        {"@@TRAX:initialize \"1,2,3\"", "3 numbers fit no region format"},
        {"@@TRAX:initialize " + Images() + " \"5,5,0,0\"", "which has no area"},
    };
    for (const auto& [line, reason] : breaks) {
        SCOPED_TRACE(line.substr(0, 60));
        Server server;
        server.ExpectQuit(line, reason, 2);
    }
    // Breaks that need an initialized session.
    const std::vector<std::pair<std::string, std::string>> later = {
        {"@@TRAX:frame \"" + PathImage(dir_.Path() / "c.png") + "\"",
         "frame with 1 images; the hello asked for 2"},
        {"@@TRAX:frame \"image:80;60;rgb;AAAA\" " + memory_depth, "bytes of data, expected 14400"},
        {"@@TRAX:frame \"image:80;60;rgb;%%%%\" " + memory_depth, "not valid base64"},
        {"@@TRAX:frame \"https://x/c.png\" " + memory_depth, "a url image"},
        {"@@TRAX:initialize \"1,1,1,1\"\n@@TRAX:initialize \"2,2,2,2\"", "a second object"},
    };
    for (const auto& [line, reason] : later) {
        SCOPED_TRACE(line.substr(0, 60));
        Server server;
        server.Send("@@TRAX:initialize \"20,15,24,18\"");
        server.Send("@@TRAX:frame " + Images());
        ASSERT_EQ(server.Read().type, TraxMessageType::kState);
        server.ExpectQuit(line, reason, 2);
    }
    Server empty;  // refused at the initialize, before any frame
    empty.ExpectQuit("@@TRAX:initialize \"5,5,0,0\"", "which has no area", 2);
}

TEST_F(TraxServerTest, AnUnreadableImageOrAFailingTrackerEndsTheSessionWithTheReason) {
    Server missing;
    missing.Send("@@TRAX:initialize \"20,15,24,18\"");
    missing.ExpectQuit(
        "@@TRAX:frame \"" + PathImage(dir_.Path() / "nope.png") + "\" \"" +
            PathImage(dir_.Path() / "d.png") + "\"",
        "color image of frame 1: " + (dir_.Path() / "nope.png").string() + ": no such file", 1);
    Server eight_bit;
    eight_bit.Send("@@TRAX:initialize \"20,15,24,18\"");
    eight_bit.ExpectQuit("@@TRAX:frame \"" + PathImage(dir_.Path() / "c.png") + "\" \"" +
                             PathImage(dir_.Path() / "d8.png") + "\"",
                         "depth must be a 16-bit single-channel image", 1);
    // The example refuses a box that covers less than 2x2 pixels of the image.
    Server outside;
    outside.Send("@@TRAX:initialize \"500,500,10,10\"");
    outside.ExpectQuit("@@TRAX:frame " + Images(), "does not cover 2x2 pixels", 1);
}

TEST_F(TraxServerTest, TheEndOfInputEndsTheSessionAndBadOptionsStopBeforeTheHello) {
    {
        Server server;
        server.Send("@@TRAX:initialize \"20,15,24,18\"");
        server.Send("@@TRAX:frame " + Images());
        server.Read();
    }  // closing its input (TrackerProcess::Stop) ends it; nothing to assert but no hang
    const auto refused = [](std::vector<std::string> extra) {
        std::vector<std::string> argv = {RGBDBENCH_CLI, "--plugin-dir", RGBDBENCH_PLUGIN_DIR,
                                         "trax-server"};
        argv.insert(argv.end(), extra.begin(), extra.end());
        TrackerProcess process(TrackerCommand{argv, {}, {}});
        try {
            process.ReadMessage(DeadlineIn(30), "its hello");
        } catch (const TrackerFailure& e) {
            return std::string(e.what()) + " | " + e.Tail();
        }
        return std::string("it said hello");
    };
    EXPECT_NE(refused({"--plugin", "nope", "--type", "x"}).find("exited with status 2"),
              std::string::npos);
    EXPECT_NE(refused({"--plugin", "nope", "--type", "x"}).find("no plugin named 'nope'"),
              std::string::npos);
    EXPECT_NE(refused({"--plugin", "example", "--type", "template_matcher", "--parameters", "[1]"})
                  .find("--parameters: not a JSON object"),
              std::string::npos);
    EXPECT_NE(
        refused({"--plugin", "example", "--type", "template_matcher", "--intrinsics", "1,2,3"})
            .find("--intrinsics: expected 4 numbers"),
        std::string::npos);
    // Parameters the plugin refuses are found before the hello.
    EXPECT_NE(refused({"--plugin", "example", "--type", "template_matcher", "--parameters",
                       R"({"search_radius_px": 0})"})
                  .find("rejected its parameters: parameter 'search_radius_px'"),
              std::string::npos);
}

}  // namespace
}  // namespace rgbdbench::trax
