// TraX messages as docs/protocol.rst ("Message format", "Escape sequences", "Named arguments")
// and the reference library (src/message.c) define them.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "harness/trax/TraxMessage.h"

namespace rgbdbench::trax {
namespace {

TraxMessage Parse(const std::string& line) {
    std::optional<TraxMessage> message = ParseTraxLine(line);
    if (!message) throw std::runtime_error("not a message: " + line);
    return *message;
}

std::string ParseError(const std::string& line) {
    try {
        ParseTraxLine(line);
    } catch (const TraxProtocolError& e) {
        return e.what();
    }
    return "";
}

TEST(TraxMessage, IsWrittenAsTheReferenceLibraryWritesIt) {
    TraxMessage hello{TraxMessageType::kHello, {}, {}};
    hello.Set("trax.version", "4");
    hello.Set("trax.name", "my tracker");
    EXPECT_EQ(FormatTraxMessage(hello),
              "@@TRAX:hello \"trax.version=4\" \"trax.name=my tracker\"\n");
    const TraxMessage state{TraxMessageType::kState, {"1,2,3,4"}, {{"confidence", "0.5"}}};
    EXPECT_EQ(FormatTraxMessage(state), "@@TRAX:state \"1,2,3,4\" \"confidence=0.5\"\n");
    EXPECT_EQ(FormatTraxMessage({TraxMessageType::kQuit, {}, {}}), "@@TRAX:quit\n");
}

TEST(TraxMessage, EscapesQuotesBackslashesAndNewlinesAndReadsThemBack) {
    const std::string nasty = "a \"quoted\" \\path\\ with\nnewline";
    TraxMessage m{TraxMessageType::kFrame, {nasty, "", "plain"}, {}};
    m.Set("trax.reason", "why: \"this\"\\that\n");
    const std::string line = FormatTraxMessage(m);
    EXPECT_EQ(line.find('\n'), line.size() - 1) << "a message is one line";
    EXPECT_NE(line.find(R"("a \"quoted\" \\path\\ with\nnewline")"), std::string::npos) << line;
    const TraxMessage back = Parse(line.substr(0, line.size() - 1));
    EXPECT_EQ(back.type, TraxMessageType::kFrame);
    EXPECT_EQ(back.arguments, (std::vector<std::string>{nasty, "", "plain"}));
    EXPECT_EQ(back.Property("trax.reason"), "why: \"this\"\\that\n");
}

TEST(TraxMessage, ReadsUnquotedArgumentsAndPropertiesWithEscapes) {
    // As in the reference library, an escaped space does not end an unquoted token.
    const TraxMessage m = Parse(R"(@@TRAX:initialize 10,20,30,40 key=va\ lue\n plain\"quote)");
    EXPECT_EQ(m.type, TraxMessageType::kInitialize);
    EXPECT_EQ(m.arguments, (std::vector<std::string>{"10,20,30,40", "plain\"quote"}));
    EXPECT_EQ(m.Property("key"), "va lue\n");
    const TraxMessage spaced = Parse("@@TRAX:frame   \"a\"    \"b\"  \r");
    EXPECT_EQ(spaced.arguments, (std::vector<std::string>{"a", "b"}));
}

TEST(TraxMessage, AnEqualsSignMakesAPropertyOnlyAfterAValidKey) {
    // Base64 ends in '=', a path may hold one: before it stand characters no key may have.
    const TraxMessage m = Parse(
        R"(@@TRAX:frame "image:2;1;gray8;AAE=" "file:///tmp/a=b.png" "data:image/png;iVBO==" "k.e_y9=v=w")");
    EXPECT_EQ(m.arguments.size(), 3u);
    EXPECT_EQ(m.arguments[0], "image:2;1;gray8;AAE=");
    EXPECT_EQ(m.arguments[1], "file:///tmp/a=b.png");
    ASSERT_EQ(m.properties.size(), 1u);
    EXPECT_EQ(m.Property("k.e_y9"), "v=w");
    // A key of 64 characters is one; of 65 it is an argument.
    const std::string k64(64, 'k'), k65(65, 'k');
    EXPECT_EQ(Parse("@@TRAX:state \"" + k64 + "=1\"").properties.size(), 1u);
    EXPECT_EQ(Parse("@@TRAX:state \"" + k65 + "=1\"").arguments.size(), 1u);
    EXPECT_TRUE(IsValidTraxKey("trax.version"));
    EXPECT_FALSE(IsValidTraxKey(""));
    EXPECT_FALSE(IsValidTraxKey("a-b"));
    EXPECT_THROW(TraxMessage().Set("bad key", "v"), std::invalid_argument);
}

TEST(TraxMessage, AKeyGivenTwiceKeepsItsLastValue) {
    const TraxMessage m = Parse(R"(@@TRAX:state "1,1,1,1" "confidence=0.1" "confidence=0.9")");
    EXPECT_EQ(m.Property("confidence"), "0.9");
    EXPECT_EQ(m.properties.size(), 1u);
}

TEST(TraxMessage, NamesAreCaseInsensitiveAndStatusMeansState) {
    EXPECT_EQ(Parse("@@TRAX:HELLO").type, TraxMessageType::kHello);
    EXPECT_EQ(Parse("@@TRAX:Status \"1,2,3,4\"").type, TraxMessageType::kState);
    EXPECT_EQ(Parse("@@TRAX:quit").arguments.size(), 0u);
}

TEST(TraxMessage, LinesWithoutThePrefixAreNotMessages) {
    EXPECT_FALSE(ParseTraxLine("loading model weights..."));
    EXPECT_FALSE(ParseTraxLine(""));
    EXPECT_FALSE(ParseTraxLine(" @@TRAX:hello"));  // the prefix starts the line
    EXPECT_FALSE(ParseTraxLine("@@TRAX"));
}

TEST(TraxMessage, MalformedMessagesAreProtocolErrors) {
    EXPECT_EQ(ParseError("@@TRAX:greet"),
              "unknown TraX message 'greet' (known: hello, initialize, frame, state, quit)");
    EXPECT_EQ(ParseError("@@TRAX:"),
              "unknown TraX message '' (known: hello, initialize, frame, state, quit)");
    EXPECT_NE(ParseError("@@TRAX:state \"1,2,3,4").find("a quoted argument is not closed"),
              std::string::npos);
    EXPECT_NE(ParseError("@@TRAX:state \"1,2,3,4\\\"").find("not closed"), std::string::npos);
    EXPECT_NE(ParseError("@@TRAX:state \"1,2\"x").find("text straight after a closing quote"),
              std::string::npos);
    EXPECT_NE(ParseError("@@TRAX:state abc\\").find("ends in an escape"), std::string::npos);
    EXPECT_NE(ParseError("@@TRAX:state\"1\"").find("a space must follow the name"),
              std::string::npos);
}

TEST(LineBuffer, CutsAStreamIntoLinesWhereverTheBytesBreak) {
    LineBuffer lines;
    const std::string stream = "@@TRAX:hello\nnoise\r\n@@TRAX:state \"1,2,3,4\"\npartial";
    for (char c : stream) lines.Append(&c, 1);
    EXPECT_EQ(lines.NextLine(), "@@TRAX:hello");
    EXPECT_EQ(lines.NextLine(), "noise\r");
    EXPECT_EQ(lines.NextLine(), "@@TRAX:state \"1,2,3,4\"");
    EXPECT_FALSE(lines.NextLine());
    EXPECT_EQ(lines.TakeRest(), "partial");
}

// Everything a LineBuffer gives for stream, appended in the given chunk sizes (cycled), each
// append followed by as many NextLine calls as give a line; the rest last, after "REST:".
std::vector<std::string> Cut(const std::string& stream, const std::vector<size_t>& chunks) {
    LineBuffer lines;
    std::vector<std::string> out;
    for (size_t at = 0, i = 0; at < stream.size(); ++i) {
        const size_t size = std::min(chunks[i % chunks.size()], stream.size() - at);
        lines.Append(stream.data() + at, size);
        at += size;
        while (std::optional<std::string> line = lines.NextLine()) out.push_back(*line);
    }
    out.push_back("REST:" + lines.TakeRest());
    return out;
}

// stream split at each '\n', the last piece (maybe empty) after "REST:".
std::vector<std::string> Split(const std::string& stream) {
    std::vector<std::string> out;
    size_t start = 0;
    for (size_t end; (end = stream.find('\n', start)) != std::string::npos; start = end + 1)
        out.push_back(stream.substr(start, end - start));
    out.push_back("REST:" + stream.substr(start));
    return out;
}

TEST(LineBuffer, GivesTheSameLinesWhereverTheStreamIsCut) {
    const std::string stream =
        "first line\n\nthird, after an empty one\n" + std::string(300, 'L') + "\nend";
    const std::vector<std::string> expected = Split(stream);
    ASSERT_EQ(expected.size(), 5u);
    for (size_t cut = 0; cut <= stream.size(); ++cut)  // in two, at every position
        EXPECT_EQ(Cut(stream, {cut, stream.size()}), expected) << "cut at " << cut;
    for (size_t size = 1; size <= stream.size(); ++size)  // in pieces of every size
        EXPECT_EQ(Cut(stream, {size}), expected) << "pieces of " << size;
}

TEST(LineBuffer, ALongLineInManyPiecesIsWhole) {
    // A line as a tracker's large state message arrives: in 64 KB reads.
    const std::string line = std::string(1 << 20, 'm') + "\r";
    EXPECT_EQ(Cut(line + "\nnext\n", {65536}), (std::vector<std::string>{line, "next", "REST:"}));
    EXPECT_EQ(Cut(line + "\nnext\n", {65535, 1, 7}),
              (std::vector<std::string>{line, "next", "REST:"}));
}

TEST(LineBuffer, LinesAfterACompactionAreWhole) {
    // Taking a long line leaves it read at the front of the buffer; looking for the next line
    // in a short remainder drops it, and what is left of the remainder must not be lost.
    LineBuffer lines;
    const std::string first(100, 'a');
    const std::string chunk = first + "\nbc";
    lines.Append(chunk.data(), chunk.size());
    EXPECT_EQ(lines.NextLine(), first);
    EXPECT_FALSE(lines.NextLine());  // "bc" looked at, the 101 bytes before it dropped
    EXPECT_EQ(lines.PendingSize(), 2u);
    lines.Append("d", 1);
    EXPECT_FALSE(lines.NextLine());
    lines.Append("\nef\ng", 5);
    EXPECT_EQ(lines.NextLine(), "bcd");
    EXPECT_EQ(lines.NextLine(), "ef");
    EXPECT_FALSE(lines.NextLine());
    EXPECT_EQ(lines.TakeRest(), "g");
}

TEST(LineBuffer, TheRestIsAllThatWasAppendedAfterTheLastLine) {
    LineBuffer lines;
    lines.Append("abc", 3);
    EXPECT_FALSE(lines.NextLine());
    lines.Append("def", 3);
    EXPECT_FALSE(lines.NextLine());
    EXPECT_EQ(lines.PendingSize(), 6u);
    EXPECT_EQ(lines.TakeRest(), "abcdef");
    EXPECT_EQ(lines.PendingSize(), 0u);
    EXPECT_EQ(lines.TakeRest(), "");
    lines.Append("g\nh", 3);  // a buffer emptied by TakeRest starts over
    EXPECT_EQ(lines.NextLine(), "g");
    EXPECT_EQ(lines.TakeRest(), "h");
}

TEST(LineBuffer, ALongLineOneByteAtATimeTakesLinearTime) {
    // Each NextLine looked for the newline from the line's start again, so a line that came in
    // many small reads was searched over and over: quadratic (this took over a minute; now tens
    // of milliseconds; the bound is loose, for a loaded machine or a sanitizer build).
    LineBuffer lines;
    const size_t length = 4 << 20;
    const auto start = std::chrono::steady_clock::now();
    for (size_t i = 0; i < length; ++i) {
        lines.Append("x", 1);
        ASSERT_FALSE(lines.NextLine());
    }
    lines.Append("\n", 1);
    const std::optional<std::string> line = lines.NextLine();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(line);
    EXPECT_EQ(line->size(), length);
    EXPECT_LT(seconds, 10.0);
}

TEST(LineBuffer, RandomCutsOfRandomTextGiveItsLines) {
    // Property: however a stream is cut into appends, the lines are the stream split at '\n'.
    std::mt19937 random(20261225);
    for (int trial = 0; trial < 500; ++trial) {
        const size_t length = std::uniform_int_distribution<size_t>(0, 3000)(random);
        // Some streams mostly newlines, some with long lines.
        const double newline = std::uniform_real_distribution<double>(0.0, 0.5)(random);
        std::bernoulli_distribution is_newline(newline);
        std::uniform_int_distribution<int> letter('a', 'z');
        std::string stream;
        for (size_t i = 0; i < length; ++i)
            stream += is_newline(random) ? '\n' : static_cast<char>(letter(random));
        std::vector<size_t> chunks(1 + trial % 17);
        const size_t largest = std::uniform_int_distribution<size_t>(1, 600)(random);
        for (size_t& size : chunks)
            size = std::uniform_int_distribution<size_t>(1, largest)(random);
        ASSERT_EQ(Cut(stream, chunks), Split(stream)) << "trial " << trial;
    }
}

}  // namespace
}  // namespace rgbdbench::trax
