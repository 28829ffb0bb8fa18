// The error of a text file that a reader refuses: where (file, line) and which dotted key, kept as
// fields so that a caller can re-attribute it (the sweep names the axis that set the key) without
// reading the message. what() is "<file>:<line>: <message>", or "<file>: <message>" without a line.
#pragma once

#include "engine/core/errors.hpp"

#include <string>

namespace gs::text {

class SourceError : public InputError {
  public:
    /// `line` 0: not known (a value built in code, a default). `key`: the dotted key the error is
    /// about ("" for none, e.g. a syntax error); `message` says what was expected and what was got.
    SourceError(std::string file, int line, std::string key, std::string message);

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& key() const { return key_; }
    const std::string& message() const { return message_; }

  private:
    std::string file_;
    int line_;
    std::string key_;
    std::string message_;
};

/// "<file>:<line>" or "<file>" when line is 0.
std::string location(const std::string& file, int line);

/// "key '<key>': expected <expected>, got <got>" (got as described, e.g. "'-3'" or "a map").
std::string expected_got(const std::string& key, const std::string& expected,
                         const std::string& got);

} // namespace gs::text
