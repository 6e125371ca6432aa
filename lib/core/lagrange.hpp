// Lagrange interpolation weights on equally spaced nodes: the one formula behind the EOP,
// CIP and Sun/Moon tables, and the derivative of a sampled series (the Level-1B export's
// range acceleration and angular acceleration).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace graceloop {

/// Weights w_a of the N-point Lagrange polynomial through nodes at 0, 1, ..., N-1, evaluated
/// at x (in units of the node spacing): f(x) = sum_a w_a f(a).
template <int N>
std::array<double, N> lagrange_weights(double x) {
  std::array<double, N> w{};
  for (int a = 0; a < N; ++a) {
    double p = 1;
    for (int b = 0; b < N; ++b)
      if (a != b) p *= (x - b) / static_cast<double>(a - b);
    w[static_cast<std::size_t>(a)] = p;
  }
  return w;
}

}  // namespace graceloop

namespace graceloop {

/// Weights of the derivative d/dx of the N-point Lagrange polynomial through nodes 0..N-1,
/// at x (per node spacing): f'(x) = sum_a w_a f(a).
template <int N>
std::array<double, N> lagrange_derivative_weights(double x) {
  std::array<double, N> w{};
  for (int a = 0; a < N; ++a) {
    double sum = 0;  // d/dx prod_{b != a} (x - b)/(a - b): one factor left out at a time
    for (int c = 0; c < N; ++c) {
      if (c == a) continue;
      double p = 1.0 / static_cast<double>(a - c);
      for (int b = 0; b < N; ++b)
        if (b != a && b != c) p *= (x - b) / static_cast<double>(a - b);
      sum += p;
    }
    w[static_cast<std::size_t>(a)] = sum;
  }
  return w;
}

/// The time derivative of an evenly sampled series (step dt) by the N-point Lagrange
/// polynomial around each sample: centred inside (N odd: the (N-1)th-order central
/// difference), one-sided within (N-1)/2 samples of the ends. Needs y.size() >= N.
template <int N>
std::vector<double> lagrange_derivative(const std::vector<double>& y, double dt) {
  static_assert(N % 2 == 1, "a centred window has an odd number of nodes");
  const std::size_t n = y.size(), half = N / 2;
  std::vector<double> d(n);
  const auto centred = lagrange_derivative_weights<N>(static_cast<double>(half));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t start = i < half ? 0 : (i + half >= n ? n - N : i - half);
    const auto w = i - start == half ? centred : lagrange_derivative_weights<N>(static_cast<double>(i - start));
    double s = 0;
    for (int a = 0; a < N; ++a) s += w[static_cast<std::size_t>(a)] * y[start + static_cast<std::size_t>(a)];
    d[i] = s / dt;
  }
  return d;
}

}  // namespace graceloop
