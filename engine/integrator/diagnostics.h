#pragma once
// Engine diagnostics (the run cannot go on) kept apart from user input errors and from
// internal invariant failures (CHIPDEM_CHECK).
#include <sstream>
#include <stdexcept>
#include <string>

namespace chipdem {

// The simulation reached a state it must not continue from (NaN, deep overlap, energy).
class SimulationError : public std::runtime_error {
 public:
  SimulationError(long step, long particle, const std::string& what)
      : std::runtime_error(format(step, particle, what)), step_(step), particle_(particle) {}
  long step() const { return step_; }
  long particle() const { return particle_; }

 private:
  static std::string format(long step, long particle, const std::string& what) {
    std::ostringstream s;
    s << "simulation stopped at step " << step;
    if (particle >= 0) s << ", particle " << particle;
    s << ": " << what;
    return s.str();
  }
  long step_, particle_;
};

// A broken internal invariant: a bug in chipdem, not a user error.
class InvariantError : public std::logic_error {
  using std::logic_error::logic_error;
};

}  // namespace chipdem

#define CHIPDEM_CHECK_LE(a, b)                                                          \
  do {                                                                                  \
    if (!((a) <= (b))) {                                                                \
      std::ostringstream chipdem_check_s;                                               \
      chipdem_check_s << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #a " <= " #b \
                      << " (" << (a) << " vs " << (b) << ")";                           \
      throw ::chipdem::InvariantError(chipdem_check_s.str());                           \
    }                                                                                   \
  } while (0)
#define CHIPDEM_CHECK_EQ(a, b)                                                          \
  do {                                                                                  \
    if (!((a) == (b))) {                                                                \
      std::ostringstream chipdem_check_s;                                               \
      chipdem_check_s << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #a " == " #b \
                      << " (" << (a) << " vs " << (b) << ")";                           \
      throw ::chipdem::InvariantError(chipdem_check_s.str());                           \
    }                                                                                   \
  } while (0)
