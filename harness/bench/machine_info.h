#pragma once
// Where a benchmark ran, for its report: date, CPU model, cores, load, driver.
#include <string>

#include "gl/gl_renderer.h"

namespace sheen {

// "2026-12-13 07:40 UTC; AMD EPYC 7B13 (2 cores), load average 3.1 2.9 2.5;
// driver llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 (Compatibility Profile) Mesa 22.3.6"
std::string machine_line(const DriverInfo& driver);

}  // namespace sheen
