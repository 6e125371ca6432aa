// The unknowns of the gravity field recovery: fully normalised spherical-harmonic
// coefficients C_nm, S_nm for degrees n = min_degree..max_degree, in an explicit order that is
// written to the output (layout::gfr::parameter_names).
//
// Order (degree-wise, as in GROOPS's "degree" numbering): for n = min..max: C_n0, then for
// m = 1..n: C_nm, S_nm. S_n0 does not exist. With min 2 and max 90 there are 8,277 unknowns.
//
// Coefficients of a whole field are stored by triangular index tri_index(n, m) = n(n+1)/2 + m,
// the layout of gravity::BasisGradient.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace graceloop::gfr {

/// Triangular index of (n, m), m <= n: n(n+1)/2 + m.
constexpr std::size_t tri(int n, int m) {
  return static_cast<std::size_t>(n) * static_cast<std::size_t>(n + 1) / 2 + static_cast<std::size_t>(m);
}

/// One unknown: C_nm (sine = false) or S_nm (sine = true).
struct Coefficient {
  int n = 0;
  int m = 0;
  bool sine = false;
  std::string name() const;  ///< "C_2_0", "S_20_3"
};

/// A gravity field's coefficients to some degree, by tri(n, m); unitless (fully normalised).
struct Coefficients {
  double gm_m3_s2 = 0;  ///< GM of the field [m^3/s^2]
  double radius_m = 0;  ///< reference radius [m]
  int max_degree = 0;
  std::vector<double> c;  ///< C_nm at tri(n, m) [1]
  std::vector<double> s;  ///< S_nm at tri(n, m) [1]
  /// A zero field of this degree.
  static Coefficients zero(double gm_m3_s2, double radius_m, int max_degree);
  /// The same field cut to a lower degree.
  Coefficients truncated(int degree) const;
};

class Parameters {
 public:
  Parameters(int min_degree, int max_degree);
  int size() const { return static_cast<int>(list_.size()); }
  int min_degree() const { return min_; }
  int max_degree() const { return max_; }
  const Coefficient& operator[](int i) const { return list_[static_cast<std::size_t>(i)]; }
  const std::vector<Coefficient>& list() const { return list_; }
  std::vector<std::string> names() const;
  /// The parameter vector of a field (its coefficients in this order).
  std::vector<double> values(const Coefficients& field) const;
  /// A field of max_degree() holding x in the parameter positions, zero elsewhere.
  Coefficients field(const std::vector<double>& x, double gm_m3_s2, double radius_m) const;

 private:
  int min_, max_;
  std::vector<Coefficient> list_;
};

/// Number of unknowns for degrees min..max: (max+1)^2 - min^2.
int parameter_count(int min_degree, int max_degree);

}  // namespace graceloop::gfr
