// Structured input errors (source_error.hpp): the location prefix of what(), and the
// "key '<key>': expected ..., got ..." message shared by the readers.
#include "engine/text/source_error.hpp"

#include <utility>

namespace gs::text {

std::string location(const std::string& file, int line) {
    return line > 0 ? file + ":" + std::to_string(line) : file;
}

SourceError::SourceError(std::string file, int line, std::string key, std::string message)
    : InputError(location(file, line) + ": " + message)
    , file_(std::move(file))
    , line_(line)
    , key_(std::move(key))
    , message_(std::move(message)) {}

std::string expected_got(const std::string& key, const std::string& expected,
                         const std::string& got) {
    return "key '" + key + "': expected " + expected + ", got " + got;
}

} // namespace gs::text
