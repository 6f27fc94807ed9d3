#pragma once
// JSON text safe for any bytes: invalid UTF-8 (a student's file, a driver
// log, a file name, which POSIX makes bytes) is replaced by U+FFFD instead of
// throwing nlohmann::json::type_error 316.
#include <string>

#include <nlohmann/json.hpp>

namespace sheen {

std::string json_text(const nlohmann::json& doc, int indent = -1);

}  // namespace sheen
