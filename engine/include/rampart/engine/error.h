#pragma once
// One error hierarchy for the whole project. Messages are complete sentences built with fmt;
// exit codes are chosen only in cli/ (cli/exit_codes.h).
#include <stdexcept>
#include <string>

namespace rampart {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad user input: an option, a file's cell or key, a model name. The message names where
// (option, or file:line:column / key), the value received and what is allowed.
class InputError : public Error {
 public:
  using Error::Error;
};

// The physics went wrong at run time: a DEM run became unstable, a fit did not converge.
class PhysicsError : public Error {
 public:
  using Error::Error;
};

// A DEM run became unstable (an overlap too deep, a velocity not finite, energy from nowhere).
// Carries the time step it ran with and the one the message suggests, so a caller that varies a
// scenario automatically (the diagnosis's candidate runs) can run it again at that step.
class Instability : public PhysicsError {
 public:
  Instability(const std::string& message, double time_step_s, double suggested_time_step_s)
      : PhysicsError(message), time_step_s(time_step_s), suggested_time_step_s(suggested_time_step_s) {}
  double time_step_s, suggested_time_step_s;
};

// Settling did not reach its kinetic-energy threshold in the time allowed: a limit the caller
// set, which the caller can name (the scenario's keys).
class SettlingTimeout : public PhysicsError {
 public:
  using PhysicsError::PhysicsError;
};

// A file could not be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

// Formats a number the way every message shows values: shortest form that round-trips.
std::string format_value(double value);

}  // namespace rampart
