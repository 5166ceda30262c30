// Numbers in messages: one formatter for every module's errors and warnings
// (each had its own copy). Internal to the library.

#ifndef HYDROFIT_UTIL_FORMAT_H_
#define HYDROFIT_UTIL_FORMAT_H_

#include <string>

namespace hydrofit {
namespace util {

/// x to `significant` digits as printf's %.*g writes it in the C locale
/// ("0.05", "1e+09", "-0", "inf", "nan"); significant is held to 1..17.
/// Messages quote 6 unless they say otherwise.
std::string Num(double x, int significant = 6);

}  // namespace util
}  // namespace hydrofit

#endif  // HYDROFIT_UTIL_FORMAT_H_
