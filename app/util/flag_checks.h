// Checks for command-line values that CLI11's own validators let through (hart render, hart
// bench, hart-demo). CLI11's Range and PositiveNumber let NaN through (every comparison with NaN
// is false), accept values a float turns into 0 or infinity (1e-50, 1e40), and word their
// refusal with every digit of DBL_MAX; and an empty value would silently mean the default.
#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include <algorithm>

#include <CLI/CLI.hpp>

#include "util/message_text.h"
#include "util/suggest.h"

namespace hart {

// The largest value a float flag takes (FLT_MAX): beyond it a float is infinite.
inline constexpr double kMaxFlagFloat = 3.4028234663852886e38;

// Accepts a decimal number v, finite and still finite (and non-zero, if v is) as a float, with
// low <= v <= high (v < high where highOpen, v > low where lowOpen). Refuses anything else with
// "expected <what>, got <text>", which CLI11 prefixes with the flag's name.
inline CLI::Validator floatFlag(double low, double high, bool lowOpen, bool highOpen, const std::string& what) {
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double value = 0.0;
            const char* end = text.data() + text.size();
            const auto [ptr, ec] = std::from_chars(text.data(), end, value);
            const bool parsed = ec == std::errc{} && ptr == end;
            const auto asFloat = static_cast<float>(value);
            const bool representable = parsed && std::isfinite(value) && std::isfinite(asFloat) && (value == 0.0 || asFloat != 0.0f);
            const bool inRange = representable && (lowOpen ? value > low : value >= low) && (highOpen ? value < high : value <= high);
            if (inRange) return {};
            const bool floatRange = parsed && std::isfinite(value) && !representable; // 1e40, 1e-50
            return "expected " + what + (floatRange ? " that a float holds" : "") + ", got " + text;
        },
        what);
}

// Refuses an empty value ("expected <what>, got an empty value"): --out "" would otherwise
// mean the default name, --camera "" the first camera, --device "" the default device.
inline CLI::Validator nonEmptyFlag(const std::string& what) {
    return CLI::Validator([=](std::string& text) -> std::string { return text.empty() ? "expected " + what + ", got an empty value" : ""; },
                          what);
}

// Accepts one of names. CLI::IsMember's refusal ("lit2 not in {paper,lit,steps}") names no
// likely intent; this one says "expected paper, lit or steps, got lit2 (did you mean lit?)". The
// help shows the names as CLI11 shows a set, {a,b,c}.
inline CLI::Validator oneOfFlag(const std::vector<std::string>& names) {
    const std::string list = wordList(names);
    std::string set;
    for (const std::string& name : names) set += (set.empty() ? "" : ",") + name;
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            if (std::find(names.begin(), names.end(), text) != names.end()) return "";
            return "expected " + list + ", got " + (text.empty() ? std::string("an empty value") : text) + didYouMean(text, names);
        },
        "{" + set + "}");
}

} // namespace hart
