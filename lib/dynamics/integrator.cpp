// The two integration methods behind Integrator (see integrator.hpp). CVODE: SUNDIALS 6 API.
#include "dynamics/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>

#include "core/error.hpp"

namespace graceloop::dynamics {

struct Integrator::Method {
  virtual ~Method() = default;
  /// Integrates to t; writes the solution at t into y and returns the status.
  virtual IntegratorStatus advance_to(double t, std::vector<double>& y) = 0;
  virtual void restart(double t, const std::vector<double>& y) = 0;
  virtual IntegratorStats stats() const = 0;
};

namespace {

// ---------------------------------------------------------------------------------------------
// CVODE
// ---------------------------------------------------------------------------------------------

int rhs_trampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* f = static_cast<Integrator::Rhs*>(user);
  (*f)(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}
void check(int flag, const char* call) {
  GRACELOOP_REQUIRE(flag >= 0, std::string(call) + " failed: " + CVodeGetReturnFlagName(flag));
}

class Cvode final : public Integrator::Method {
 public:
  Cvode(std::size_t n, Integrator::Rhs rhs, const IntegratorSettings& s, double t0, const std::vector<double>& y0)
      : rhs_(std::move(rhs)), n_(n) {
    GRACELOOP_REQUIRE(s.absolute_tolerance.size() == n, "tolerance size must equal n");
    check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
    y_ = N_VNew_Serial(static_cast<sunindextype>(n), ctx_);
    abstol_ = N_VNew_Serial(static_cast<sunindextype>(n), ctx_);
    std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y_));
    std::copy(s.absolute_tolerance.begin(), s.absolute_tolerance.end(), N_VGetArrayPointer(abstol_));
    cvode_ = CVodeCreate(CV_ADAMS, ctx_);
    GRACELOOP_REQUIRE(cvode_, "CVodeCreate failed");
    check(CVodeInit(cvode_, rhs_trampoline, t0, y_), "CVodeInit");
    check(CVodeSetUserData(cvode_, &rhs_), "CVodeSetUserData");
    check(CVodeSVtolerances(cvode_, s.relative_tolerance, abstol_), "CVodeSVtolerances");
    nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    check(CVodeSetNonlinearSolver(cvode_, nls_), "CVodeSetNonlinearSolver");
    check(CVodeSetMaxOrd(cvode_, s.max_order), "CVodeSetMaxOrd");
    check(CVodeSetMaxNumSteps(cvode_, s.max_steps), "CVodeSetMaxNumSteps");
    if (s.max_step_s > 0) check(CVodeSetMaxStep(cvode_, s.max_step_s), "CVodeSetMaxStep");
  }
  ~Cvode() override {
    if (cvode_) CVodeFree(&cvode_);
    if (nls_) SUNNonlinSolFree(nls_);
    if (abstol_) N_VDestroy(abstol_);
    if (y_) N_VDestroy(y_);
    if (ctx_) SUNContext_Free(&ctx_);
  }
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  IntegratorStatus advance_to(double t, std::vector<double>& y) override {
    sunrealtype tret = t;
    int flag = CVode(cvode_, t, y_, &tret, CV_NORMAL);
    const double* p = N_VGetArrayPointer(y_);
    std::copy(p, p + n_, y.begin());
    return {flag, flag < 0 ? CVodeGetReturnFlagName(flag) : ""};
  }
  void restart(double t, const std::vector<double>& y) override {
    std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_));
    check(CVodeReInit(cvode_, t, y_), "CVodeReInit");
  }
  IntegratorStats stats() const override {
    IntegratorStats s;
    long v = 0;
    CVodeGetNumSteps(cvode_, &v);
    s.steps = v;
    CVodeGetNumRhsEvals(cvode_, &v);
    s.rhs_evaluations = v;
    CVodeGetNumErrTestFails(cvode_, &v);
    s.error_test_failures = v;
    CVodeGetNumNonlinSolvConvFails(cvode_, &v);
    s.nonlinear_failures = v;
    CVodeGetLastStep(cvode_, &s.last_step_s);
    return s;
  }

 private:
  Integrator::Rhs rhs_;
  std::size_t n_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, abstol_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  void* cvode_ = nullptr;
};

// ---------------------------------------------------------------------------------------------
// Fixed-step Adams-Bashforth-Moulton PECE
// ---------------------------------------------------------------------------------------------

/// Integration weights w_j = int_0^s L_j(tau) dtau of the Lagrange basis on `nodes` (in units of
/// the step), by a 16-point Gauss-Legendre rule on [0, s] (exact up to degree 31), in long
/// double so that the weights are exact to double precision for up to ~20 nodes.
std::vector<double> adams_weights(const std::vector<long double>& nodes, double s) {
  static const auto gauss = [] {
    constexpr int m = 16;
    std::array<std::pair<long double, long double>, m> r{};  // (node on [0, 1], weight)
    for (int i = 0; i < m; ++i) {
      long double x = std::cos(M_PI * (i + 0.75) / (m + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        long double p0 = 1, p1 = x;
        for (int k = 1; k < m; ++k) {
          long double p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
          p0 = p1;
          p1 = p2;
        }
        dp = m * (x * p1 - p0) / (x * x - 1);
        long double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-19L) break;
      }
      r[static_cast<std::size_t>(i)] = {0.5L * (1 - x), 1.0L / ((1 - x * x) * dp * dp)};  // weight on [0, 1]
    }
    return r;
  }();
  std::vector<double> w(nodes.size());
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    long double sum = 0;
    for (const auto& [x, wx] : gauss) {
      const long double tau = x * s;
      long double l = 1;
      for (std::size_t m = 0; m < nodes.size(); ++m)
        if (m != j) l *= (tau - nodes[m]) / (nodes[j] - nodes[m]);
      sum += wx * l;
    }
    w[j] = static_cast<double>(sum * s);
  }
  return w;
}

class Adams final : public Integrator::Method {
 public:
  Adams(std::size_t n, Integrator::Rhs rhs, const IntegratorSettings& s, double t0, const std::vector<double>& y0)
      : rhs_(std::move(rhs)), n_(n), k_(s.order), h_(s.step_s) {
    GRACELOOP_REQUIRE(k_ >= 2 && k_ <= 16, "Adams order must be in 2..16");
    GRACELOOP_REQUIRE(h_ > 0, "Adams step must be positive");
    std::vector<long double> pred, corr;
    for (int j = 0; j < k_; ++j) pred.push_back(-j);          // f_N, f_N-1, ..., f_N-k+1
    for (int j = 0; j <= k_; ++j) corr.push_back(1 - j);      // f_N+1, f_N, ..., f_N-k+1
    predictor_ = adams_weights(pred, 1.0);
    corrector_ = adams_weights(corr, 1.0);
    restart(t0, y0);
  }

  void restart(double t, const std::vector<double>& y) override {
    t0_ = t;
    started_ = false;
    y_.assign(y.begin(), y.end());
    y_low_.assign(n_, 0.0);
    y_prev_ = y_;
    f_.clear();
    start_states_.clear();
    last_ = 0;
    steps_ = 0;  // counts since the last (re)start, as CVODE's
    evaluations_ = 0;
  }

  IntegratorStatus advance_to(double t, std::vector<double>& y) override {
    if (!started_) start();
    while (time_of(last_) < t) step();
    if (t == time_of(last_)) {
      y = y_;
      return {};
    }
    interpolate(t, y);
    return {};
  }

  IntegratorStats stats() const override {
    IntegratorStats s;
    s.steps = steps_;
    s.rhs_evaluations = evaluations_;
    s.last_step_s = h_;
    return s;
  }

 private:
  double time_of(long i) const { return t0_ + static_cast<double>(i) * h_; }
  std::vector<double> f(double t, const std::vector<double>& y) {
    std::vector<double> d(n_);
    rhs_(t, y.data(), d.data());
    ++evaluations_;
    return d;
  }

  /// The first k - 1 steps: classical RK4 with 32 substeps per step. Its velocity error
  /// (~1e-12 m/s for LEO) shows after a day as ~1 um along track (Kepler case: 3 um with 16
  /// substeps, 1 um with 32, 0.5 um with 64 at twice the cost: 1,408 evaluations per start).
  void start() {
    started_ = true;
    constexpr int substeps = 32;
    const double hs = h_ / substeps;
    f_.push_front(f(t0_, y_));
    start_states_.push_back(y_);
    std::vector<double> y = y_, tmp(n_);
    for (int j = 1; j < k_; ++j) {
      for (int m = 0; m < substeps; ++m) {
        const double t = time_of(j - 1) + m * hs;
        auto k1 = f(t, y);
        for (std::size_t e = 0; e < n_; ++e) tmp[e] = y[e] + 0.5 * hs * k1[e];
        auto k2 = f(t + 0.5 * hs, tmp);
        for (std::size_t e = 0; e < n_; ++e) tmp[e] = y[e] + 0.5 * hs * k2[e];
        auto k3 = f(t + 0.5 * hs, tmp);
        for (std::size_t e = 0; e < n_; ++e) tmp[e] = y[e] + hs * k3[e];
        auto k4 = f(t + hs, tmp);
        for (std::size_t e = 0; e < n_; ++e) y[e] += hs / 6 * (k1[e] + 2 * k2[e] + 2 * k3[e] + k4[e]);
      }
      start_states_.push_back(y);
      f_.push_front(f(time_of(j), y));
      ++steps_;
    }
    y_prev_ = start_states_[static_cast<std::size_t>(k_ - 2)];
    y_ = y;
    last_ = k_ - 1;
  }

  /// One PECE step from t_N to t_N+1 (f_ holds f_N, f_N-1, ... at the front).
  void step() {
    const double t1 = time_of(last_ + 1);
    std::vector<double> y(n_);
    for (std::size_t e = 0; e < n_; ++e) {
      double sum = 0;
      for (int j = 0; j < k_; ++j) sum += predictor_[static_cast<std::size_t>(j)] * f_[static_cast<std::size_t>(j)][e];
      y[e] = y_[e] + h_ * sum;
    }
    const std::vector<double> f_predicted = f(t1, y);
    y_prev_ = y_;
    for (std::size_t e = 0; e < n_; ++e) {
      double sum = corrector_[0] * f_predicted[e];
      for (int j = 1; j <= k_; ++j) sum += corrector_[static_cast<std::size_t>(j)] * f_[static_cast<std::size_t>(j - 1)][e];
      // y_N+1 = y_N + h sum, Kahan-compensated.
      const double increment = h_ * sum - y_low_[e];
      const double next = y_[e] + increment;
      y_low_[e] = (next - y_[e]) - increment;
      y_[e] = next;
    }
    f_.push_front(f(t1, y_));
    if (f_.size() > static_cast<std::size_t>(k_ + 1)) f_.pop_back();
    ++last_;
    ++steps_;
  }

  /// The solution at t in (t_N-1, t_N) (or inside the start-up steps): the polynomial through the
  /// derivatives at the nodes, integrated from the step point below t.
  void interpolate(double t, std::vector<double>& y) {
    long base = last_ - 1;
    int region = -1;  // -1: regular steps (nodes N, N-1, ..., N-k); j: start-up, base j
    if (last_ <= k_ - 1 || time_of(k_ - 1) >= t) {
      GRACELOOP_REQUIRE(last_ == k_ - 1, "Adams output inside the start-up steps after the start-up (time went back)");
      base = std::max(0L, static_cast<long>(std::floor((t - t0_) / h_)));
      base = std::min(base, static_cast<long>(k_ - 2));
      region = static_cast<int>(base);
    }
    GRACELOOP_REQUIRE(region >= 0 || t > time_of(base), "Adams output before the previous step (time went back)");
    const double s = (t - time_of(base)) / h_;
    const std::vector<double>& w = weights(region, s);
    const std::vector<double>& y0 = region < 0 ? y_prev_ : start_states_[static_cast<std::size_t>(base)];
    for (std::size_t e = 0; e < n_; ++e) {
      double sum = 0;
      for (std::size_t j = 0; j < w.size(); ++j) {
        // regular: f_ front is f_N (node 1 relative to base N-1); start-up: node i is f_(k-1-i) from the front
        const std::vector<double>& fj = region < 0 ? f_[j] : f_[static_cast<std::size_t>(k_ - 1) - j];
        sum += w[j] * fj[e];
      }
      y[e] = y0[e] + h_ * sum;
    }
  }

  /// Weights for region (see interpolate) and fraction s, cached (tick fractions repeat).
  const std::vector<double>& weights(int region, double s) {
    auto key = std::make_pair(region, s);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    std::vector<long double> nodes;
    if (region < 0)
      for (int j = 0; j <= k_; ++j) nodes.push_back(1 - j);
    else
      for (int i = 0; i < k_; ++i) nodes.push_back(i - region);
    if (cache_.size() > 1024) cache_.clear();
    return cache_.emplace(key, adams_weights(nodes, s)).first->second;
  }

  Integrator::Rhs rhs_;
  std::size_t n_;
  int k_;
  double h_;
  std::vector<double> predictor_, corrector_;
  double t0_ = 0;
  bool started_ = false;
  long last_ = 0;                                  // index N of the latest step point
  std::vector<double> y_, y_low_, y_prev_;         // y_N (and its compensation), y_N-1
  std::deque<std::vector<double>> f_;              // f_N, f_N-1, ..., f_N-k
  std::vector<std::vector<double>> start_states_;  // y_0 .. y_k-1
  std::map<std::pair<int, double>, std::vector<double>> cache_;
  long steps_ = 0, evaluations_ = 0;
};

}  // namespace

Integrator::Integrator(std::size_t n, Rhs rhs, IntegratorSettings s, double t0, const std::vector<double>& y0)
    : y_(y0), t_(t0) {
  GRACELOOP_REQUIRE(y0.size() == n, "state size must equal n");
  if (s.method == "cvode")
    impl_ = std::make_unique<Cvode>(n, std::move(rhs), s, t0, y0);
  else if (s.method == "adams")
    impl_ = std::make_unique<Adams>(n, std::move(rhs), s, t0, y0);
  else
    GRACELOOP_REQUIRE(false, "unknown integrator method '" + s.method + "' (adams or cvode)");
}

Integrator::~Integrator() = default;

IntegratorStatus Integrator::advance_to(double t) {
  IntegratorStatus st = impl_->advance_to(t, y_);
  t_ = t;
  return st;
}

void Integrator::restart(double t, const std::vector<double>& y) {
  GRACELOOP_REQUIRE(y.size() == y_.size(), "restart state size");
  impl_->restart(t, y);
  y_ = y;
  t_ = t;
}

IntegratorStats Integrator::stats() const { return impl_->stats(); }

}  // namespace graceloop::dynamics
