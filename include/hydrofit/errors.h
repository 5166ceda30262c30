// Error types of hydrofit.
//
// InputError: a user's mistake in an input file or on the command line. The
// message names the file, the key path (or line), the offending value and what
// was expected, so it can be shown to the user as it is.
//
// DivergenceError: the time integration blew up. The message names the time,
// the degree of freedom and its value, and the likely cause.

#ifndef HYDROFIT_ERRORS_H_
#define HYDROFIT_ERRORS_H_

#include <stdexcept>
#include <string>

namespace hydrofit {

/// A user's mistake in an input (file, key or line, value, expectation).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message)
      : std::runtime_error(message) {}
};

/// The simulation diverged (non-finite or absurd state).
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(const std::string& message, double time)
      : std::runtime_error(message), time_(time) {}
  /// Simulation time [s] at which divergence was detected.
  double time() const { return time_; }

 private:
  double time_;
};

/// A run stopped by a signal (SIGINT, SIGTERM) before its outputs were
/// written; signal() is the signal's number (the exit status is 128 + it).
class InterruptedError : public std::runtime_error {
 public:
  InterruptedError(const std::string& message, int signal)
      : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace hydrofit

#endif  // HYDROFIT_ERRORS_H_
