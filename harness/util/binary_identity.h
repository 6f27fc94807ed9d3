#pragma once
// The running sheen binary, by its size and modification time: what a file
// cache keys its entries by, so that a rebuilt binary (its CPU reference or
// procedural textures perhaps changed) makes them afresh.
#include <string>

namespace sheen {

// "SIZE-MTIME" of /proc/self/exe, or "unknown"; computed once per process.
const std::string& running_binary_identity();

}  // namespace sheen
