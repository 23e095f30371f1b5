// TraX messages as docs/protocol.rst ("Message format", "Escape sequences", "Named arguments")
// and the reference library (src/message.c) define them.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rgbdbench::trax
