#include "finding.h"

#include <cstdio>
#include <cstdlib>

namespace sheen::fuzz {

void finding(const std::string& what) {
  std::fprintf(stderr, "sheen fuzz: finding: %s\n", what.c_str());
  std::abort();
}

}  // namespace sheen::fuzz
