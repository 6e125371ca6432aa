// The ocean tide as time-variable changes of the geopotential's coefficients, IERS Conventions
// 2010 sec. 6.3, eq. 6.15, from a model file in the conventions' format (fes2004_Cnm-Snm.dat of
// the IERS Conventions Centre: FES2004, 10 main waves to d/o 100 and 6 long-period waves to d/o
// 50, with the equilibrium Om1, Om2; EOT11a or FES2014 in the same format work alike):
//   dCbar_nm - i dSbar_nm = sum_f sum_(+,-) (C+-_f,nm -+ i S+-_f,nm) e^(+- i theta_f),
// that is
//   dCbar_nm = sum_f (C+ + C-) cos theta_f + (S+ + S-) sin theta_f,
//   dSbar_nm = sum_f (S+ - S-) cos theta_f - (C+ - C-) sin theta_f,
// theta_f = sum_i n_i beta_i from the wave's Doodson number (tides/arguments.hpp), degrees
// >= 2 (the file's degree-1 lines are not used: the geocentre stays the centre of mass).
// The waves are the file's: no admittance for minor waves (the conventions allow them; their
// effect is a few per cent of the major waves'), no nodal corrections (the file's waves are
// the main lines, and FES gives no satellite lines).
//
// File format: header lines until the first data line, then per line
//   Doodson Darwin n m DelC+ DelS+ DelC- DelS-
// with the Doodson number as in 255.555 (a leading 0 dropped: 55.565 is 055.565) and the
// coefficients in units of 1e-11. A malformed line is an InputError naming the file and line.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gravity/icgem.hpp"
#include "tides/arguments.hpp"

namespace graceloop::tides {

/// One wave of the model.
struct OceanWave {
  std::string doodson;               ///< e.g. "255.555"
  std::string darwin;                ///< e.g. "M2"
  std::array<int, 6> multipliers{};  ///< Doodson multipliers n_1..n_6 of tau, s, h, p, N', p_s
  int degree = 0;                    ///< its highest degree with a nonzero coefficient (>= 2 kept)
  /// C+, S+, C-, S- [1] in triangular order (gravity::tri_index), degrees 0..the model's.
  std::vector<double> c_plus, s_plus, c_minus, s_minus;
};

class OceanTideModel {
 public:
  /// Reads `file`, keeping degrees 2..max_degree (-1: all the file has). InputError for a
  /// malformed line, a degree or order out of range, or max_degree above the file's.
  static OceanTideModel read(const std::filesystem::path& file, int max_degree = -1);
  int degree() const { return degree_; }
  /// The same model to a lower degree (degree >= degree(): unchanged).
  OceanTideModel truncated(int degree) const;
  /// The model with a seeded random error: every C+-, S+- of wave f and degree n plus
  /// relative sigma_f,n z, z ~ N(0, 1) (core/random.hpp, the stream keyed by `seed` and the
  /// wave's Doodson number, z index 4 tri(n, m) + j for C+, S+, C-, S-), sigma_f,n the RMS of
  /// the wave's C+-, S+- of degree n (S of order 0 excluded and kept zero). So the error's
  /// degree RMS is `relative` times the wave's at every degree (in expectation): a stand-in
  /// for the difference between two tide models (docs/gfr.md, "Truth and background").
  /// relative >= 0; 0 gives the model unchanged.
  OceanTideModel with_error(double relative, std::uint64_t seed) const;
  const std::vector<OceanWave>& waves() const { return waves_; }
  /// dCbar, dSbar of degrees 0..degree() (zero below 2) at the instant's arguments, with GM
  /// and R as given (those of the field the changes are added to).
  gravity::Coefficients at(const TideArguments& arguments, double gm_m3_s2, double radius_m) const;

 private:
  int degree_ = 0;
  std::vector<OceanWave> waves_;
  /// Per wave (as waves_), the sums of eq. 6.15 up to its degree: C+ + C-, S+ + S-, S+ - S-,
  /// C+ - C- (triangular), for an evaluation that streams each wave once.
  struct Sums {
    std::vector<double> c_sum, s_sum, s_diff, c_diff;
  };
  std::vector<Sums> sums_;
  void index();
};

}  // namespace graceloop::tides
