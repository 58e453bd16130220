// The one way an option's values get their names: each option is an enum with a table of
// {value, name, help} rows (option_values.h), and every parser, name, CLI11 check, bench --configs
// key, scene-file field and demo menu reads that table. A new value is one row.
#pragma once

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "util/usage_error.h"
#include "util/message_text.h"
#include "util/suggest.h"

namespace hart {

template <class Enum>
struct OptionValue {
    Enum value;
    const char* name; // literals: a name is also a C string (messages, ImGui)
    const char* help;
    bool offered = true; // false: a value the program reports by name but no flag or menu offers
};

// Specialized once per option in option_values.h, as `static constexpr std::array values`.
template <class Enum>
struct OptionTable;

template <class Enum>
constexpr const auto& optionValues() {
    return OptionTable<Enum>::values;
}

// The value's name; "?" for a value outside the table (a cast from a number).
template <class Enum>
constexpr const char* optionName(Enum value) {
    for (const auto& row : optionValues<Enum>()) {
        if (row.value == value) return row.name;
    }
    return "?";
}

template <class Enum>
std::optional<Enum> findOption(std::string_view name) {
    for (const auto& row : optionValues<Enum>()) {
        if (row.offered && std::string_view(row.name) == name) return row.value;
    }
    return std::nullopt;
}

// The values a flag or menu offers, in table order.
template <class Enum>
std::vector<Enum> offeredValues() {
    std::vector<Enum> values;
    for (const auto& row : optionValues<Enum>()) {
        if (row.offered) values.push_back(row.value);
    }
    return values;
}

// Their names, and after them `extra` (a flag's own words, such as "auto"): oneOfFlag's list.
template <class Enum>
std::vector<std::string> offeredNames(std::initializer_list<std::string_view> extra = {}) {
    std::vector<std::string> names;
    for (const auto& row : optionValues<Enum>()) {
        if (row.offered) names.emplace_back(row.name);
    }
    for (std::string_view word : extra) names.emplace_back(word);
    return names;
}

template <class Enum>
std::string offeredList(std::initializer_list<std::string_view> extra = {}) {
    return wordList(offeredNames<Enum>(extra));
}

// "a (what a does), b (...) or c (...)": a flag's help from the table.
template <class Enum>
std::string offeredHelp() {
    std::vector<std::string> words;
    for (const auto& row : optionValues<Enum>()) {
        if (!row.offered) continue;
        words.push_back(std::string(row.name) + (*row.help ? " (" + std::string(row.help) + ")" : ""));
    }
    return wordList(words);
}

// The value named `name`, or a UsageError "<flag> <name>: expected a, b or c" with the closest.
template <class Enum>
Enum parseOption(const std::string& name, const std::string& flag) {
    if (const std::optional<Enum> value = findOption<Enum>(name)) return *value;
    throw UsageError(flag + " " + name + ": expected " + offeredList<Enum>() + didYouMean(name, offeredNames<Enum>()));
}

} // namespace hart
