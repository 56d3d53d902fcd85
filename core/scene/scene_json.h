#pragma once
#include <nlohmann/json.hpp>

#include <string>

namespace mv {

// The scene file's text as a JSON document, or an InputError naming the source, the line and column, and
// the key path of what is wrong: a number too large for a double, a duplicate key, a file past the scene
// format's limits (refused before its document takes memory), or malformed JSON.
nlohmann::json parseJson(const std::string& text, const std::string& source);

} // namespace mv
