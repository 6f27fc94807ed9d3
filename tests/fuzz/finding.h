#pragma once
// A broken promise that no sanitizer sees (an exception sheen would report as
// exit 70, a wrong result): one line on stderr, then abort(), which libFuzzer
// reports as a crash and keeps the input of.
#include <string>

namespace sheen::fuzz {

[[noreturn]] void finding(const std::string& what);

}  // namespace sheen::fuzz
