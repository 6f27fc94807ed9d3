#pragma once
// A fuzzer's input as fields: the harnesses that take several values (a file
// and its overrides, sources and a log, arguments) separate them with one byte.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sheen::fuzz {

// The fields of data between separators; at least one (possibly empty).
std::vector<std::string> split_input(const std::uint8_t* data, std::size_t size, char separator);

// fields[i], or "" past the end.
std::string field(const std::vector<std::string>& fields, std::size_t i);

}  // namespace sheen::fuzz
