// ICGEM gravity field files (.gfc): reader and evaluation of the coefficients at an epoch.
//
// Formats: ICGEM format 1.0 (Barthelmes & Foerste 2011, "The ICGEM-format", GFZ Potsdam) and
// 2.0 (Ince et al. 2019, ESSD 11:647; header `format icgem2.0`), whose time-variable lines hold
// a validity interval [t0, t1) each (gfct, trnd: ... t0 t1; acos, asin: ... t0 t1 period) and
// apply inside it only, with t0 their reference epoch (piecewise models such as EIGEN-6S4);
// static (key gfc) and with the time-variable keys of that document: gfct (value at the
// reference epoch t0, given as yyyymmdd or yyyymmdd.hhmm in the last column), trnd (trend per
// year), acos / asin (amplitudes of cos / sin with the period in years in the last column):
//   C(t) = C_gfct + C_trnd dt + sum_P [C_acos,P cos(2 pi dt / P) + C_asin,P sin(2 pi dt / P)],
//   dt = (t - t0) in years of 365.25 days (likewise S); in 2.0 each term (gfct included) counts
//   for t0 <= t < t1 only, and the static part is the gfc lines plus each coefficient's gfct
//   of its earliest interval.
// Header keys honoured: earth_gravity_constant, radius, max_degree, errors (all required),
// norm (fully_normalized, the default, or unnormalized: converted), tide_system (kept as given),
// product_type (must be gravity_field if present), modelname, format.
// Coefficients are returned fully normalized in triangular order tri_index(n,m); absent
// degree-1 terms are zero; C00 and every (n,m) with n >= 2 up to max_degree must be present.
// Physical checks (cheap, at the line): GM and radius are the Earth's (plausible_*), C00 = 1
// to the digits the file prints, and every coefficient beyond degree 0 is at most
// max_coefficient in size once fully normalised (a value in the wrong column, unit or
// exponent is refused, not flown).
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace graceloop::gravity {

/// The Earth's GM [m^3/s^2] and reference radius [m] as a field may state them: real fields
/// give 3.986004415e14..3.986004418e14 and 6378136.3..6378137; the windows refuse km units.
inline constexpr double plausible_gm_m3_s2[2] = {3.98e14, 3.99e14};
inline constexpr double plausible_radius_m[2] = {6.3e6, 6.4e6};
/// Largest fully normalised |C|, |S| accepted beyond degree 0 [1]: 20x the Earth's largest,
/// C20 = -4.84e-4 (Kaula's rule puts the others near 1e-5/n^2; time-variable terms are below 1e-8).
inline constexpr double max_coefficient = 1e-2;

/// What a .gfc header says.
struct IcgemHeader {
  std::string model_name;      ///< modelname
  double gm_m3_s2 = 0;         ///< earth_gravity_constant [m^3/s^2]
  double radius_m = 0;         ///< radius [m]
  int max_degree = 0;          ///< max_degree of the file
  std::string norm;            ///< "fully_normalized" or "unnormalized" (as in the file)
  std::string tide_system;     ///< e.g. "tide_free", "zero_tide"; "unknown" when absent
  std::string errors;          ///< "no", "formal", "calibrated" or "calibrated_and_formal"
  std::string format;          ///< e.g. "icgem1.0"; empty when absent
};

/// The header of a .gfc file alone (what IcgemModel::read checks of it, the same InputErrors),
/// without reading its coefficients: e.g. a stage's up-front check of the degree.
IcgemHeader read_icgem_header(const std::filesystem::path& file);

/// Fully normalized coefficients of one epoch (triangular order, see tri_index).
struct Coefficients {
  double gm_m3_s2 = 0;  ///< [m^3/s^2]
  double radius_m = 0;  ///< [m]
  int degree = 0;       ///< maximum degree held
  std::vector<double> c, s;              ///< Cbar_nm, Sbar_nm [1]
  std::vector<double> sigma_c, sigma_s;  ///< formal (else calibrated) errors of the static part [1]; 0 if none
  double cnm(int n, int m) const;
  double snm(int n, int m) const;
};

/// a + b coefficient by coefficient, to the higher of their degrees, in a's GM and R (b's must
/// be the same; the caller's to ensure); the formal errors are dropped.
Coefficients plus(Coefficients a, const Coefficients& b);

/// A .gfc model, truncated to a degree, with its time-variable terms.
class IcgemModel {
 public:
  /// Reads the file keeping degrees <= max_degree (-1: the file's max_degree). Throws
  /// InputError (file, line, what was expected) for malformed input and when max_degree
  /// exceeds the file's.
  static IcgemModel read(const std::filesystem::path& file, int max_degree = -1);

  const IcgemHeader& header() const { return header_; }
  int degree() const { return degree_; }
  bool time_variable() const { return !terms_.empty(); }

  /// Coefficients at an epoch given as a Modified Julian Date in TT [d] (a placeholder for
  /// lib/time's types; the t0 dates of the file are read as TT, the difference is immaterial).
  Coefficients at_epoch_mjd_tt(double epoch_mjd_tt) const;
  /// Mean of the coefficients over [begin, end] (MJD TT [d], begin <= end): each term's
  /// exact time average (trend: its value at the middle; A cos(w dt): A (sin(w dt_e) -
  /// sin(w dt_b)) / (w (dt_e - dt_b)), likewise sine). begin == end gives at_epoch_mjd_tt.
  Coefficients mean_over_mjd_tt(double begin_mjd_tt, double end_mjd_tt) const;
  /// Highest degree with a time-variable term (-1 when there is none).
  int time_variable_degree() const;
  /// The static part (gfc, and gfct at its t0) without trends or periodic terms.
  Coefficients static_part() const { return base_; }

  /// One time-variable term of coefficient (n, m).
  struct Term {
    /// offset: an icgem2.0 gfct's value within its interval, relative to the static part.
    enum class Kind { trend, cosine, sine, offset } kind;
    std::size_t index;  ///< tri_index(n,m)
    double t0_mjd;      ///< reference epoch: the gfct line's of (n,m) (1.0) or the line's own t0 (2.0) [d]
    double period_y;    ///< period [yr] (0 for the trend and offset)
    double c, s;        ///< amplitude (trend: per year) [1 or 1/yr]
    double t1_mjd = std::numeric_limits<double>::infinity();  ///< end of validity (2.0; 1.0: none) [d]
  };
  const std::vector<Term>& terms() const { return terms_; }

 private:
  IcgemHeader header_;
  int degree_ = 0;
  Coefficients base_;
  std::vector<Term> terms_;
};

/// A static field as an ICGEM 2.0 file's text: `comments` (free lines before the header, e.g.
/// provenance), the header (product_type gravity_field, modelname, earth_gravity_constant,
/// radius, max_degree, errors, norm fully_normalized, tide_system, format icgem2.0) and one
/// gfc line per (n, m) with %.16e values, which read back to the same doubles. Sigmas are
/// written when `errors` is not "no" (sigma_c, sigma_s of the coefficients).
std::string format_icgem(const IcgemHeader& header, const Coefficients& coefficients, const std::vector<std::string>& comments);

}  // namespace graceloop::gravity
