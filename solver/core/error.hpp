#pragma once
// Typed errors of the solver library. Library code throws; only app/ prints and sets the exit code.
// Every error names what is wrong (the scene key or the file), and what to change.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace suffosion {

// Base of all suffosion errors: a problem, the place it refers to (scene key, file:line, lattice node)
// and the fix the user should apply.
class Error : public std::runtime_error {
 public:
  Error(std::string where, std::string problem, std::string fix);
  const std::string& where() const noexcept { return where_; }
  const std::string& problem() const noexcept { return problem_; }
  const std::string& fix() const noexcept { return fix_; }

 private:
  std::string where_, problem_, fix_;
};

// A scene (or any input) value that is missing, unknown, malformed or out of range.
class SceneError : public Error {
 public:
  using Error::Error;
};

// A scene whose lattice units fall outside the model's validity (tau, Mach, compressibility).
class UnitsError : public Error {
 public:
  using Error::Error;
};

// A run that went numerically unstable; `step` is the step at which it was detected.
class InstabilityError : public Error {
 public:
  InstabilityError(std::int64_t step, std::string where, std::string problem, std::string fix);
  std::int64_t step() const noexcept { return step_; }

 private:
  std::int64_t step_;
};

// A file that cannot be written or read.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace suffosion
