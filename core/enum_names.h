#pragma once
// One table of spellings per enum, and the conversions both ways from it: the command line, the scene
// reader, the window and the JSON all spell an enum from here, so the spellings cannot drift apart.
// An enum opts in with a specialisation of EnumNames holding `static constexpr std::array names` of
// {value, "spelling"} pairs, the default first.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mv {

template <typename E>
struct EnumNames;

template <typename E>
const char* toString(E value)
{
    for (const auto& [v, name] : EnumNames<E>::names)
        if (v == value)
            return name;
    return EnumNames<E>::names.front().second;
}

template <typename E>
std::optional<E> fromString(std::string_view text)
{
    for (const auto& [v, name] : EnumNames<E>::names)
        if (text == name)
            return v;
    return std::nullopt;
}

// Every spelling, in table order (for option checks and menus).
template <typename E>
std::vector<std::string> enumNames()
{
    std::vector<std::string> out;
    out.reserve(EnumNames<E>::names.size());
    for (const auto& entry : EnumNames<E>::names)
        out.emplace_back(entry.second);
    return out;
}

// "a, b or c": for messages and --help.
template <typename E>
std::string enumList()
{
    std::string out;
    const auto& names = EnumNames<E>::names;
    for (size_t k = 0; k < names.size(); ++k)
        out += std::string(k == 0 ? "" : (k + 1 == names.size() ? " or " : ", ")) + names[k].second;
    return out;
}

} // namespace mv
