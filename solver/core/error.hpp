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

// The lattice velocity |u| a fluid node reached and the hard limit it passed (lattice units); reached = 0
// when an instability is of another kind (NaN, non-positive density).
struct LatticeSpeedExcess {
  double reached = 0.0, limit = 0.0;
};

// A run that went numerically unstable; `step` is the step at which it was detected. A velocity excess
// carries its numbers, so that a caller who knows the scene's units can name the lattice speed that would
// have held it (units::UnitSystem::speed_advice).
class InstabilityError : public Error {
 public:
  InstabilityError(std::int64_t step, std::string where, std::string problem, std::string fix,
                   LatticeSpeedExcess excess = {});
  std::int64_t step() const noexcept { return step_; }
  const LatticeSpeedExcess& speed_excess() const noexcept { return excess_; }

 private:
  std::int64_t step_;
  LatticeSpeedExcess excess_;
};

// A file that cannot be written or read.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace suffosion
