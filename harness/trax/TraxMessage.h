// TraX protocol messages (votchallenge/trax, docs/protocol.rst and its reference library): one
// line each, "@@TRAX:<name>" then space-separated arguments, each either "key=value" (a named
// argument, a property) or a plain argument, quoted with double quotes when it holds spaces,
// with \" \\ and \n as the only escapes. A message never spans lines (a newline inside an
// argument is written \n), so a stream is read line by line; a line without the prefix is the
// other side's own output, not a message.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rgbdbench::trax {

// The prefix every message line starts with.
inline constexpr const char* kTraxPrefix = "@@TRAX:";

// The protocol version we speak (multi-object sessions, region-only initialize).
inline constexpr int kTraxVersion = 4;

// A violation of the protocol: a line that starts like a message but cannot be one, a
// message in the wrong state, an argument that cannot be decoded. The session ends.
class TraxProtocolError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class TraxMessageType { kHello, kInitialize, kFrame, kState, kQuit };

// "hello", "initialize", "frame", "state", "quit".
const char* TraxMessageName(TraxMessageType type);

struct TraxMessage {
    TraxMessageType type = TraxMessageType::kQuit;
    std::vector<std::string> arguments;
    // In the order they came; a key given twice keeps its last value (Set).
    std::vector<std::pair<std::string, std::string>> properties;

    // The value of key, or nullopt.
    std::optional<std::string> Property(const std::string& key) const;
    // Adds key=value, or replaces the value of key. Throws std::invalid_argument for an
    // invalid key (see IsValidTraxKey).
    void Set(const std::string& key, const std::string& value);
};

// A property key: 1 to 64 characters, letters, digits, '.' and '_'.
bool IsValidTraxKey(const std::string& key);

// The message as one line, newline included: every argument and property quoted and escaped,
// arguments first, as the reference library writes them.
std::string FormatTraxMessage(const TraxMessage& message);

// Parses one line (without its newline; a trailing '\r' is allowed). nullopt when the line is
// not a message (no prefix: the other side's own output). Throws TraxProtocolError for a line
// that starts with the prefix but is malformed: an unknown message name, an unterminated
// quote, a dangling escape, text straight after a closing quote. Names are case-insensitive
// and "status" is read as "state", as the reference library does.
std::optional<TraxMessage> ParseTraxLine(const std::string& line);

// Cuts a byte stream into lines (without the newline). Each byte is searched for the newline
// once, however many appends a line comes in.
class LineBuffer {
public:
    void Append(const char* bytes, size_t size) { pending_.append(bytes, size); }
    // The next complete line, or nullopt.
    std::optional<std::string> NextLine();
    // What is left without a newline (the last line of a stream that ended without one).
    std::string TakeRest();
    size_t PendingSize() const { return pending_.size() - start_; }

private:
    // Invariant: start_ <= scanned_ <= pending_.size(), and pending_[start_, scanned_) holds
    // no newline. Before start_: lines already given, dropped now and then.
    std::string pending_;
    size_t start_ = 0;
    size_t scanned_ = 0;
};

}  // namespace rgbdbench::trax
