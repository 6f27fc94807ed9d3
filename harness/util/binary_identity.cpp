#include "util/binary_identity.h"

#include <filesystem>

namespace sheen {
namespace fs = std::filesystem;

const std::string& running_binary_identity() {
  static const std::string identity = [] {
    std::error_code ec;
    const fs::path self = fs::canonical("/proc/self/exe", ec);
    if (ec) return std::string("unknown");
    const auto size = fs::file_size(self, ec);
    if (ec) return std::string("unknown");
    const auto time = fs::last_write_time(self, ec).time_since_epoch().count();
    return ec ? std::string("unknown") : std::to_string(size) + "-" + std::to_string(time);
  }();
  return identity;
}

}  // namespace sheen
