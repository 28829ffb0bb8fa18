// Wall-clock time stamps for provenance and reports (UTC, ISO 8601).
#pragma once

#include <ctime>
#include <string>

namespace gs {

/// Current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
inline std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

} // namespace gs
