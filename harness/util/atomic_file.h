#pragma once
// Outputs are never half-written: a new file or a regular file is written to a
// temporary file beside the target, then rename(2)d over it, which POSIX makes
// atomic within one file system. Anything else already at the target (a
// symlink, /dev/stdout, a FIFO, a device) is written through as it is:
// renaming over it would replace the link or the device with a regular file.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace sheen {

// True if write_file_atomic replaces `target` by rename: nothing is there, or
// a regular file (not a symlink to one).
bool is_replaced_atomically(const std::filesystem::path& target);

// If is_replaced_atomically(target): calls write(tmp_path) and renames
// tmp_path to target on success; on any exception the temporary file is
// removed and the exception propagates, target untouched. Otherwise calls
// write(target), which opens it as it is (following a symlink). Throws
// Error(ExitCode::output) if the rename fails.
void write_file_atomic(const std::filesystem::path& target,
                       const std::function<void(const std::filesystem::path& tmp)>& write);

// The target's file name if `file_name` is one of write_file_atomic's
// temporary files (".NAME.tmp-PID-N", left behind by a killed process),
// nullopt otherwise.
std::optional<std::string> temporary_file_target(const std::string& file_name);

// write_file_atomic of bytes in memory: Error(ExitCode::output)
// "TARGET: WHAT: REASON" if they cannot be written (/dev/full: "No space
// left on device").
void write_bytes_file(const std::filesystem::path& target, const void* data, std::size_t size,
                      const char* what = "cannot write");

// write_bytes_file of a text (JSON, CSV, Markdown, HTML, a script).
void write_text_file(const std::filesystem::path& target, const std::string& text);

}  // namespace sheen
