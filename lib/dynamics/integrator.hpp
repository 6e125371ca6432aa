// The orbit integrator for an ODE system y' = f(t, y) of fixed size, two methods:
//
// - `adams` (default): fixed-step Adams-Bashforth-Moulton of order k in PECE form (predictor
//   Adams-Bashforth with k back values, corrector Adams-Moulton of order k + 1, one evaluation
//   after each; Hairer, Norsett and Wanner, Solving ODEs I, sec. III.1), steps at t0 + n h
//   exactly (the time is never accumulated), the state summed with compensation (Kahan) so that
//   round-off does not grow with the number of steps. Started by classical RK4 with 32
//   substeps per step over the first k - 1 steps. Output between steps: the corrector's
//   polynomial integrated to the fraction of the step (order k + 1 too).
// - `cvode`: SUNDIALS CVODE (variable-order Adams-Moulton, fixed-point iteration: the non-stiff
//   setting; Hindmarsh et al. 2005, ACM TOMS 31(3) 363) with scalar relative and
//   per-component absolute tolerances; output between steps from its Nordsieck array.
//
// Why the fixed-step method is the default: docs/orbit.md ("The integration scheme"). CVODE at
// rtol ~1e-14 works at the round-off floor where its error estimates are noise, so its error
// after a day is erratic (0.01-1.7 mm for the Kepler case, not decreasing with the tolerance).
//
// advance_to(t) integrates to t (the methods step past t as needed and return the
// interpolated solution there; their internal state is never reset by this call).
// restart(t, y) is an explicit re-initialisation (used at checkpoint boundaries only, so that
// an unbroken and a resumed run follow the same path).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace graceloop::dynamics {

struct IntegratorSettings {
  std::string method = "adams";             ///< adams (fixed-step ABM PECE) | cvode
  double step_s = 5.0;                      ///< adams: step h [s]
  int order = 12;                           ///< adams: back values k (predictor order k, corrector k + 1)
  double relative_tolerance = 1e-12;        ///< cvode: rtol [1]
  std::vector<double> absolute_tolerance;   ///< cvode: atol per component (state units)
  int max_order = 12;                       ///< cvode: Adams maximum order (1..12)
  long max_steps = 100000;                  ///< cvode: max internal steps per advance_to call
  double max_step_s = 0;                    ///< cvode: maximum internal step [s] (0: none)
};

struct IntegratorStats {
  long steps = 0;           ///< internal steps
  long rhs_evaluations = 0; ///< evaluations of f
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  double last_step_s = 0;   ///< last internal step [s]
};

/// A numerical failure of CVODE (status code and flag name), returned, not thrown.
struct IntegratorStatus {
  int flag = 0;          ///< CVODE return flag (>= 0 success)
  std::string message;   ///< CVodeGetReturnFlagName
  bool ok() const { return flag >= 0; }
};

class Integrator {
 public:
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  Integrator(std::size_t n, Rhs rhs, IntegratorSettings settings, double t0, const std::vector<double>& y0);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// Integrates to t (interpolated solution at t). The state is then state().
  IntegratorStatus advance_to(double t);
  /// Re-initialises at (t, y) (history dropped, as a fresh start).
  void restart(double t, const std::vector<double>& y);
  const std::vector<double>& state() const { return y_; }
  double time() const { return t_; }
  IntegratorStats stats() const;

  struct Method;  // the implementation of one method

 private:
  std::unique_ptr<Method> impl_;
  std::vector<double> y_;
  double t_ = 0;
};

}  // namespace graceloop::dynamics
