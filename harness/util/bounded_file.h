#pragma once
// Reading a whole input file with a size cap. Every file sheen reads as input
// (scenes, shaders, images) comes through here, so that a FIFO, a device such
// as /dev/zero or a huge file is refused before anything is read or allocated
// for it (docs/reliability.md, "Limits").
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace sheen {

// The file's bytes, if it is a regular file of at most max_bytes. Otherwise
// Error(ExitCode::input, "FILE: cannot read WHAT: REASON"), REASON one of
// "no such file", "not a regular file", "N bytes; the limit is M" or the
// system's reason (e.g. "File name too long").
std::string read_bounded_file(const std::filesystem::path& file, std::uintmax_t max_bytes, std::string_view what);

// "1 MiB", "257 MiB", "12345 bytes": a limit as the messages and docs give it.
std::string byte_count_text(std::uintmax_t bytes);

}  // namespace sheen
