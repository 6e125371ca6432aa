// A reference integrator for the orbit tests, independent of CVODE: the implicit Runge-Kutta
// method of Gauss-Legendre collocation with s stages (order 2s; Hairer, Norsett and Wanner,
// Solving ODEs I, sec. II.7, Theorem 7.7) at a fixed step, the stage equations solved by
// fixed-point iteration to round-off. Nodes c_i are the roots of the shifted Legendre
// polynomial P_s(2c - 1) (Newton iteration); a_ij = int_0^{c_i} l_j, b_j = int_0^1 l_j with the
// Lagrange basis l_j on the nodes (integrated exactly by an s-point Gauss rule on [0, c_i]).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace graceloop::test {

class GaussLegendre {
 public:
  using Rhs = std::function<void(double t, const std::vector<double>& y, std::vector<double>& ydot)>;

  explicit GaussLegendre(int stages) : s_(stages), c_(nodes(stages)), b_(stages), a_(stages, std::vector<double>(stages)) {
    // Lagrange basis l_j integrated with the s-point Gauss rule mapped to [0, x].
    const std::vector<double> w01 = weights01(c_);
    auto integral = [&](int j, double x) {
      double sum = 0;
      for (int q = 0; q < s_; ++q) sum += x * w01[q] * basis(j, x * c_[q]);
      return sum;
    };
    for (int j = 0; j < s_; ++j) {
      b_[j] = integral(j, 1.0);
      for (int i = 0; i < s_; ++i) a_[i][j] = integral(j, c_[i]);
    }
  }

  /// One step of size h from (t, y); y is replaced by the solution at t + h. The stage values
  /// start from the previous step's collocation polynomial extrapolated (when the step size is
  /// unchanged), and iterate until the relative change stops decreasing (round-off).
  void step(const Rhs& f, double t, double h, std::vector<double>& y) {
    const std::size_t n = y.size();
    std::vector<std::vector<double>> k(s_, std::vector<double>(n)), k_new = k;
    std::vector<double> stage(n);
    if (previous_.size() == static_cast<std::size_t>(s_) && previous_h_ == h) {
      for (int i = 0; i < s_; ++i)
        for (std::size_t e = 0; e < n; ++e) {
          double sum = 0;
          for (int j = 0; j < s_; ++j) sum += basis(j, 1.0 + c_[i]) * previous_[j][e];
          k[i][e] = sum;
        }
    } else {
      std::vector<double> f0(n);
      f(t, y, f0);
      for (auto& ki : k) ki = f0;
    }
    double last = INFINITY;
    for (int it = 0; it < 40; ++it) {
      double change = 0;
      for (int i = 0; i < s_; ++i) {
        for (std::size_t e = 0; e < n; ++e) {
          double sum = 0;
          for (int j = 0; j < s_; ++j) sum += a_[i][j] * k[j][e];
          stage[e] = y[e] + h * sum;
        }
        f(t + c_[i] * h, stage, k_new[i]);
        // relative to the size of each 3-vector (positions' and velocities' derivatives)
        for (std::size_t b = 0; b + 3 <= n; b += 3) {
          double scale = std::max({std::abs(k_new[i][b]), std::abs(k_new[i][b + 1]), std::abs(k_new[i][b + 2])});
          for (std::size_t e = b; e < b + 3; ++e) change = std::max(change, std::abs(k_new[i][e] - k[i][e]) / scale);
        }
      }
      k.swap(k_new);
      ++iterations_;
      if (change == 0 || (change >= last && change < 1e-12)) break;
      last = change;
    }
    for (std::size_t e = 0; e < n; ++e) {
      double sum = 0;
      for (int j = 0; j < s_; ++j) sum += b_[j] * k[j][e];
      y[e] += h * sum;
    }
    previous_ = k;
    previous_h_ = h;
  }
  long iterations() const { return iterations_; }

 private:
  /// Roots of the Legendre polynomial P_s on [-1, 1] (Newton from Chebyshev guesses), mapped to [0, 1].
  static std::vector<double> nodes(int s) {
    std::vector<double> c(s);
    for (int i = 0; i < s; ++i) {
      double x = std::cos(M_PI * (i + 0.75) / (s + 0.5));
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = x;  // recurrence (n+1) P_{n+1} = (2n+1) x P_n - n P_{n-1}
        for (int m = 1; m < s; ++m) {
          double p2 = ((2 * m + 1) * x * p1 - m * p0) / (m + 1);
          p0 = p1;
          p1 = p2;
        }
        double dp = s * (x * p1 - p0) / (x * x - 1);
        double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-17) break;
      }
      c[i] = 0.5 * (1 - x);
    }
    std::sort(c.begin(), c.end());
    return c;
  }
  /// Gauss weights on [0, 1] for the nodes c: w_j = int_0^1 l_j, from the exactness of the rule for
  /// degree 2s - 1, solved as the moment equations sum_j w_j c_j^m = 1/(m+1), m < s.
  static std::vector<double> weights01(const std::vector<double>& c) {
    const int s = static_cast<int>(c.size());
    std::vector<std::vector<double>> m(s, std::vector<double>(s + 1));
    for (int r = 0; r < s; ++r) {
      for (int j = 0; j < s; ++j) m[r][j] = std::pow(c[j], r);
      m[r][s] = 1.0 / (r + 1);
    }
    for (int p = 0; p < s; ++p) {  // Gauss-Jordan with partial pivoting
      int best = p;
      for (int r = p + 1; r < s; ++r)
        if (std::abs(m[r][p]) > std::abs(m[best][p])) best = r;
      std::swap(m[p], m[best]);
      for (int r = 0; r < s; ++r)
        if (r != p) {
          double f = m[r][p] / m[p][p];
          for (int j = p; j <= s; ++j) m[r][j] -= f * m[p][j];
        }
    }
    std::vector<double> w(s);
    for (int j = 0; j < s; ++j) w[j] = m[j][s] / m[j][j];
    return w;
  }
  double basis(int j, double x) const {
    double p = 1;
    for (int m = 0; m < s_; ++m)
      if (m != j) p *= (x - c_[m]) / (c_[j] - c_[m]);
    return p;
  }

  int s_;
  std::vector<double> c_, b_;
  std::vector<std::vector<double>> a_;
  std::vector<std::vector<double>> previous_;  // stage derivatives of the last step
  double previous_h_ = 0;
  long iterations_ = 0;
};

}  // namespace graceloop::test
