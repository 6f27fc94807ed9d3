#include "bench/machine_info.h"

#include <fmt/format.h>

#include <ctime>
#include <fstream>
#include <thread>

namespace sheen {
namespace {

// /proc/cpuinfo's first "model name" (what lscpu shows); Linux only.
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
      return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return "n/a";
  return fmt::format("{} {} {}", one, five, fifteen);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &tm);
  return text;
}

}  // namespace

std::string machine_line(const DriverInfo& driver) {
  return fmt::format("{}; {} ({} cores), load average {}; driver {} | {}", utc_now(), cpu_model(),
                     std::thread::hardware_concurrency(), load_average(), driver.renderer, driver.version);
}

}  // namespace sheen
