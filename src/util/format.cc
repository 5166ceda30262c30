#include "util/format.h"

#include <algorithm>
#include <cstdio>

namespace hydrofit {
namespace util {

std::string Num(double x, int significant) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*g", std::clamp(significant, 1, 17), x);
  return buf;
}

}  // namespace util
}  // namespace hydrofit
