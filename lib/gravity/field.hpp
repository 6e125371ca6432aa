// Spherical-harmonic synthesis of the geopotential in the Earth-fixed frame: potential,
// acceleration and the full gravity-gradient tensor of a fully normalized coefficient set.
//
// Method: normalized Cartesian (pole-free) Cunningham harmonics Ebar_nm (gravity/solid.hpp;
// Montenbruck & Gill 2000, sec. 3.2.4-3.2.5, normalized with the column recursion of Holmes &
// Featherstone 2002). With U = GM/R sum Re[(Cbar - i Sbar) Ebar_nm], each output (U, a_x, a_y,
// a_z, T_xx ... T_zz) is sum Re[G_q(n,k) Ebar_nk] with complex weights G_q that follow from
// the normalized derivative rules of eq. 3.33 (M&G) and are precomputed once per field; one
// evaluation is the recursion plus two FMAs per (n,k) and output, vectorised over the order k,
// with no storage of Ebar and no allocation after a thread's first call. High-degree sectorials
// near the poles are carried with extended exponents (Fukushima 2012), so the synthesis holds
// at the poles (also exactly x = y = 0) and to degree 2190. The loops are compiled once per
// instruction set (gravity/isa.hpp, kernels.cpp); a field runs the copy chosen for the process.
#pragma once

#include <Eigen/Core>

#include <complex>
#include <vector>

#include "gravity/icgem.hpp"
#include "gravity/isa.hpp"
#include "gravity/solid.hpp"

namespace graceloop::gravity {

namespace detail {
struct Kernels;
/// Weights of sum Re[G_q(n,k) Ebar_nk] for a few outputs q, in rows n padded to a multiple of
/// 4 orders (zeros in the padding), with the recursion coefficients in the same layout.
struct WeightTable {
  int lmax = 0;                  ///< highest degree of Ebar used
  int outputs = 0;               ///< number of outputs q
  std::size_t stride = 0;        ///< padded size of one weight array
  std::vector<std::size_t> row;  ///< offset of row n
  std::vector<double> g;         ///< array 2q: real, 2q+1: imaginary weights of output q
  std::vector<double> a, b;      ///< a_nm, b_nm (Holmes & Featherstone 2002 eq. 12-13)
};
}  // namespace detail

/// The acceleration weights of rows 0..rows of a field's table for a changed low-degree part.
/// A field whose coefficients of degrees 0..L change along time (tides: rows = L + 1, the
/// acceleration rows n carrying the coefficients of degree n - 1) is the same synthesis with
/// these rows in place of the table's (the potential is linear in the coefficients): one pass,
/// as for the static field.
struct WeightPrefix {
  int rows = -1;          ///< rows 0..rows replaced (-1: none)
  std::vector<double> g;  ///< their weights, in the table's layout
};

/// Potential and acceleration at one point.
struct PotentialAcceleration {
  double potential_m2_s2;              ///< U [m^2/s^2] (positive, U = GM/r for a point mass)
  Eigen::Vector3d acceleration_itrf_m_s2;  ///< grad U, Earth-fixed [m/s^2]
};

/// Potential, acceleration and gravity-gradient tensor at one point.
struct GravityGradient {
  double potential_m2_s2;                  ///< U [m^2/s^2]
  Eigen::Vector3d acceleration_itrf_m_s2;  ///< grad U, Earth-fixed [m/s^2]
  Eigen::Matrix3d gradient_itrf_1_s2;      ///< d2U/dx_i dx_j, Earth-fixed, symmetric [1/s^2]
};

class SphericalHarmonicField {
 public:
  /// What the field is prepared for: acceleration only (half the memory; d/o 2190 tables take
  /// 0.15 GB for the acceleration and 0.4 GB more for the tensor) or also the gradient tensor.
  enum class Outputs { acceleration, acceleration_and_gradient };
  /// The whole coefficient set (degree coefficients.degree); `isa` the kernel copy that
  /// evaluates it (isa.hpp; the process's choice unless a test compares paths).
  explicit SphericalHarmonicField(const Coefficients& coefficients,
                                  Outputs outputs = Outputs::acceleration_and_gradient, Isa isa = active_isa());
  int degree() const { return degree_; }
  double gm_m3_s2() const { return gm_m3_s2_; }  ///< [m^3/s^2]
  double radius_m() const { return radius_m_; }  ///< [m]

  /// r_itrf_m: Earth-fixed point [m], finite, with |r| >= min_radius_m().
  PotentialAcceleration potential_acceleration(const Eigen::Vector3d& r_itrf_m) const;
  /// Needs Outputs::acceleration_and_gradient.
  GravityGradient gravity_gradient(const Eigen::Vector3d& r_itrf_m) const;
  /// Smallest radius at which the harmonics stay inside the double range [m]
  /// (R 2^(-900/(N+3)): far below the surface for any practical degree).
  double min_radius_m() const { return min_radius_m_; }

  /// The weights of this field plus `delta` (fully normalized, in this field's GM and R; its
  /// degrees above degree() are dropped): rows 0..min(delta.degree, degree()) + 1.
  WeightPrefix corrected(const Coefficients& delta) const;
  /// The synthesis with the rows of a prefix of this field (corrected() here or of the
  /// TimeVariableField around it) in place of its own.
  PotentialAcceleration potential_acceleration(const Eigen::Vector3d& r_itrf_m, const WeightPrefix& prefix) const;
  /// The same with the rows base + w (next - base) of two prefixes of equal rows (corrections
  /// linearly interpolated between two instants, w in [0, 1]), in one pass.
  PotentialAcceleration potential_acceleration(const Eigen::Vector3d& r_itrf_m, const WeightPrefix& base, const WeightPrefix& rate,
                                               double w) const;

 private:
  friend class TimeVariableField;
  /// The table's weights of rows 0..rows of `delta` alone, added into g (same layout).
  void add_weights(const Coefficients& delta, int rows, std::vector<double>& g) const;
  int degree_;
  double gm_m3_s2_, radius_m_, min_radius_m_;
  detail::Recurrence rec_;
  detail::WeightTable acc_, full_;  ///< (U, a) to degree N+1; (U, a, T) to degree N+2
  const detail::Kernels* kernels_;  ///< the instruction set's kernels (static tables)
};

/// The field of an ICGEM model with its time-variable terms (trend, annual, semi-annual)
/// along time: the coefficients evaluated at nodes t_k = k h (seconds since an epoch, k
/// integer) and linearly interpolated in between,
///   C(t) = C(t_k) + (t - t_k)/h [C(t_{k+1}) - C(t_k)],   t_k <= t < t_{k+1}.
/// A trend is interpolated exactly; a periodic term A cos(2 pi t/P + phi) with an error of at
/// most h^2/8 (2 pi/P)^2 |A| (the bound of linear interpolation, max|f''| h^2/8): with
/// h = 1 d, 3.7e-5 |A| for P = 1 yr and 1.5e-4 |A| for P = 0.5 yr.
/// The synthesis is the static field's with the weight rows of the time-variable degrees
/// (0 .. time-variable degree + 1) interpolated in the same pass (the potential is linear in
/// the coefficients), so an evaluation costs about the static one. The interval weights are
/// precomputed for [t_begin, t_end]: the field is immutable and its value at t depends on t
/// only (the same at any call order, e.g. after a restart).
class TimeVariableField {
 public:
  /// model: the file's model (truncated to the degree wanted); epoch_mjd_tt: t = 0 [MJD TT];
  /// step_s: h [s] > 0; the nodes cover [t_begin_s, t_end_s] [s since the epoch]; isa: as
  /// for SphericalHarmonicField.
  TimeVariableField(const IcgemModel& model, double epoch_mjd_tt, double step_s, double t_begin_s, double t_end_s,
                    Isa isa = active_isa());
  int degree() const { return static_.degree(); }
  double gm_m3_s2() const { return static_.gm_m3_s2(); }  ///< [m^3/s^2]
  double radius_m() const { return static_.radius_m(); }  ///< [m]
  double step_s() const { return step_s_; }               ///< node spacing h [s]
  int time_variable_degree() const { return tv_degree_; }  ///< highest time-variable degree
  /// Potential and acceleration with the coefficients at t_s [s since the epoch], inside
  /// the covered span (PreconditionError otherwise).
  PotentialAcceleration potential_acceleration(double t_s, const Eigen::Vector3d& r_itrf_m) const;
  /// The interpolated coefficients at t_s (those the synthesis uses).
  Coefficients coefficients_at(double t_s) const;
  /// The weights at t_s plus `delta` (as SphericalHarmonicField::corrected): evaluated with
  /// static_field().potential_acceleration(r, prefix).
  WeightPrefix corrected(double t_s, const Coefficients& delta) const;
  const SphericalHarmonicField& static_field() const { return static_; }

 private:
  /// Interval index of t_s and the interpolation weight (t - t_k)/h in [0, 1].
  std::pair<std::size_t, double> interval(double t_s) const;
  IcgemModel model_;
  double epoch_mjd_tt_, step_s_;
  int tv_degree_;
  long first_node_;              ///< k of the first node
  std::size_t intervals_ = 0;    ///< number of intervals held
  SphericalHarmonicField static_;  ///< coefficients at the epoch: the rows above the time-variable ones
  int rows_ = -1;                ///< weight rows 0..rows_ interpolated
  std::size_t prefix_ = 0;       ///< doubles per interval and array
  std::vector<double> base_, rate_;  ///< per interval: weights at t_k, and t_{k+1} minus t_k
};

/// The fully normalized solid harmonics of one point, Ebar_nm(r) = (R/r)^(n+1) Pbar_nm(sin phi)
/// exp(i m lambda) for n <= lmax (solid.hpp's recursion), in triangular order (tri_index): for
/// models that need the harmonics themselves at a few points (the bodies that raise the tides).
/// r_m: finite, nonzero [m]; radius_m: R [m].
std::vector<std::complex<double>> solid_harmonics(const Eigen::Vector3d& r_m, double radius_m, int lmax);

}  // namespace graceloop::gravity
