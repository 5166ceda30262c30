// Private to src/: a job's progress line, to the caller's callback when it
// gave one (the Python module's progress=callable), else on stderr when
// progress was asked for.

#ifndef HYDROFIT_APP_PROGRESS_LINE_H_
#define HYDROFIT_APP_PROGRESS_LINE_H_

#include <cstdarg>
#include <cstdio>
#include <functional>
#include <string>

namespace hydrofit {
namespace app_internal {

using ProgressSink = std::function<void(const std::string& line)>;

/// Formats one line (printf's format, without the newline) and passes it to
/// `sink` when set, else prints it on stderr when `print`.
inline void ProgressLine(const ProgressSink& sink, bool print,
                         const char* format, ...)
    __attribute__((format(printf, 3, 4)));

inline void ProgressLine(const ProgressSink& sink, bool print,
                         const char* format, ...) {
  if (!sink && !print) return;
  char buf[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  if (sink) {
    sink(buf);
  } else {
    std::fprintf(stderr, "%s\n", buf);
  }
}

}  // namespace app_internal
}  // namespace hydrofit

#endif  // HYDROFIT_APP_PROGRESS_LINE_H_
