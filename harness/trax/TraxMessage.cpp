#include "harness/trax/TraxMessage.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace rgbdbench::trax {

namespace {

bool IsKeyCharacter(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_';
}

std::string Lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

std::optional<TraxMessageType> TypeOf(const std::string& name) {
    const std::string lower = Lower(name);
    if (lower == "hello") return TraxMessageType::kHello;
    if (lower == "initialize") return TraxMessageType::kInitialize;
    if (lower == "frame") return TraxMessageType::kFrame;
    if (lower == "state" || lower == "status") return TraxMessageType::kState;
    if (lower == "quit") return TraxMessageType::kQuit;
    return std::nullopt;
}

// The first of the characters in `set` at or after `from`, or text.size(): one memchr per
// character, each bounded by what the one before found (an image argument is megabytes, and
// memchr scans them many times faster than a loop over the set).
size_t FindFirst(const std::string& text, size_t from, const char* set) {
    size_t end = text.size();
    for (const char* c = set; *c; ++c) {
        if (from >= end) break;
        const void* hit = std::memchr(text.data() + from, *c, end - from);
        if (hit) end = static_cast<size_t>(static_cast<const char*>(hit) - text.data());
    }
    return end;
}

void AppendQuoted(std::string& out, const std::string& text) {
    out += '"';
    for (size_t i = 0; i < text.size();) {
        const size_t stop = FindFirst(text, i, "\"\\\n");
        out.append(text, i, stop - i);
        if (stop == text.size()) break;
        out += '\\';
        out += text[stop] == '\n' ? 'n' : text[stop];
        i = stop + 1;
    }
    out += '"';
}

// Adds one token: a property when it has the form key=value with a valid key before the first
// '=', else an argument (base64 and paths hold '=' after characters no key may have).
void AddToken(TraxMessage& message, std::string token) {
    const size_t equals = token.find('=');
    if (equals != std::string::npos && IsValidTraxKey(token.substr(0, equals))) {
        message.Set(token.substr(0, equals), token.substr(equals + 1));
        return;
    }
    message.arguments.push_back(std::move(token));
}

}  // namespace

const char* TraxMessageName(TraxMessageType type) {
    switch (type) {
        case TraxMessageType::kHello: return "hello";
        case TraxMessageType::kInitialize: return "initialize";
        case TraxMessageType::kFrame: return "frame";
        case TraxMessageType::kState: return "state";
        case TraxMessageType::kQuit: return "quit";
    }
    return "?";
}

bool IsValidTraxKey(const std::string& key) {
    if (key.empty() || key.size() > 64) return false;
    for (char c : key)
        if (!IsKeyCharacter(c)) return false;
    return true;
}

std::optional<std::string> TraxMessage::Property(const std::string& key) const {
    for (const auto& [k, v] : properties)
        if (k == key) return v;
    return std::nullopt;
}

void TraxMessage::Set(const std::string& key, const std::string& value) {
    if (!IsValidTraxKey(key))
        throw std::invalid_argument("'" + key + "' is not a valid TraX property key");
    for (auto& [k, v] : properties)
        if (k == key) {
            v = value;
            return;
        }
    properties.emplace_back(key, value);
}

std::string FormatTraxMessage(const TraxMessage& message) {
    std::string out = kTraxPrefix;
    out += TraxMessageName(message.type);
    for (const std::string& argument : message.arguments) {
        out += ' ';
        AppendQuoted(out, argument);
    }
    for (const auto& [key, value] : message.properties) {
        if (!IsValidTraxKey(key))
            throw std::invalid_argument("'" + key + "' is not a valid TraX property key");
        out += ' ';
        AppendQuoted(out, key + "=" + value);
    }
    out += '\n';
    return out;
}

std::optional<TraxMessage> ParseTraxLine(const std::string& raw) {
    const std::string prefix = kTraxPrefix;
    if (raw.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
    std::string line = raw;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    size_t i = prefix.size();
    size_t name_end = i;
    while (name_end < line.size() && std::isalnum(static_cast<unsigned char>(line[name_end])))
        ++name_end;
    const std::string name = line.substr(i, name_end - i);
    if (name_end < line.size() && line[name_end] != ' ')
        throw TraxProtocolError("malformed TraX message (a space must follow the name '" + name +
                                "'): " + raw.substr(0, 120));
    const std::optional<TraxMessageType> type = TypeOf(name);
    if (!type)
        throw TraxProtocolError("unknown TraX message '" + name +
                                "' (known: hello, initialize, frame, state, quit)");
    TraxMessage message;
    message.type = *type;
    i = name_end;
    while (i < line.size()) {
        if (line[i] == ' ' || line[i] == '\r') {
            ++i;
            continue;
        }
        std::string token;
        if (line[i] == '"') {
            ++i;
            bool closed = false;
            while (i < line.size()) {
                // Copy the run up to the next quote or escape at once (images are megabytes).
                const size_t stop = FindFirst(line, i, "\"\\");
                if (stop == line.size()) {
                    i = line.size();
                    break;
                }
                token.append(line, i, stop - i);
                i = stop + 1;
                if (line[stop] == '"') {
                    closed = true;
                    break;
                }
                if (i >= line.size()) break;  // a dangling escape: not closed
                const char e = line[i++];
                token += e == 'n' ? '\n' : e;
            }
            if (!closed)
                throw TraxProtocolError("malformed TraX " + name +
                                        " message: a quoted argument is not closed");
            if (i < line.size() && line[i] != ' ')
                throw TraxProtocolError("malformed TraX " + name +
                                        " message: text straight after a closing quote");
        } else {
            while (i < line.size() && line[i] != ' ') {
                const size_t stop = FindFirst(line, i, " \\");
                token.append(line, i, stop - i);
                i = stop;
                if (i >= line.size() || line[i] == ' ') break;
                if (++i >= line.size())  // past the backslash
                    throw TraxProtocolError("malformed TraX " + name +
                                            " message: it ends in an escape character");
                const char e = line[i++];
                token += e == 'n' ? '\n' : e;
            }
        }
        AddToken(message, std::move(token));
    }
    return message;
}

std::optional<std::string> LineBuffer::NextLine() {
    const size_t end = pending_.find('\n', scanned_);
    if (end == std::string::npos) {
        scanned_ = pending_.size();
        if (start_ > 0 && start_ * 2 > pending_.size()) {  // compact now and then
            pending_.erase(0, start_);
            scanned_ -= start_;
            start_ = 0;
        }
        return std::nullopt;
    }
    std::string line = pending_.substr(start_, end - start_);
    start_ = scanned_ = end + 1;
    return line;
}

std::string LineBuffer::TakeRest() {
    std::string rest = pending_.substr(start_);
    pending_.clear();
    start_ = scanned_ = 0;
    return rest;
}

}  // namespace rgbdbench::trax
