#pragma once
// The current date and minute in UTC, as the measured files say when they were measured
// (the governor's curves: `tradeoff --curve`, `replay --measure-curves`).
#include <ctime>
#include <string>

namespace parallax {

inline std::string utc_date() {
    const std::time_t now = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    return text;
}

}  // namespace parallax
