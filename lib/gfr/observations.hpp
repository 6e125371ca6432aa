// Range-acceleration observations of the acceleration approach and their design matrix.
//
// Functional model (eq. of Leipner et al., sec. "Gravity field recovery"; e.g. Rummel 1979,
// Ditmar & van Eck van der Sluijs 2004):
//
//   rho_ddot = (grad V(r_B) - grad V(r_A)) . e_AB  +  rdot_AB . edot_AB
//
// with e_AB = r_AB / |r_AB|. The second ("centrifugal") term depends on the orbit only:
// rdot_AB . edot_AB = (|rdot_AB|^2 - (rdot_AB . e_AB)^2) / |r_AB| from inertial positions and
// velocities. Two variants (Settings::functional_model):
//   gradient_only     Leipner et al.'s optimistic QACC variant: the observation is the gradient
//                     term alone (the centrifugal term is neither observed nor modelled);
//   with_centrifugal  the observation is the full rho_ddot, and the centrifugal term computed
//                     from the orbit is subtracted before the adjustment (reduced observation).
//
// The gradient term is linear in the coefficients: its partial derivative with respect to
// C_nm (S_nm) is basis_c(r_B) . e - basis_c(r_A) . e, where basis_c is the gradient of
// GM/R (R/r)^(n+1) Pbar_nm(sin phi) cos(m lambda) (sin for S), supplied by a GradientBasis
// (gravity::BasisGradient in the program).
#pragma once

#include <Eigen/Core>

#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "gfr/orbit.hpp"
#include "gravity/basis.hpp"
#include "gravity/icgem.hpp"
#include "gfr/parameters.hpp"
#include "parallel/mpi.hpp"

namespace graceloop::gfr {

/// e . grad of every basis function of degrees 0..max_degree at r, into dc / ds by tri(n, m)
/// (each of size tri(max_degree + 1, 0)). [m/s^2 per unit coefficient]
using ProjectedGradient = std::function<void(const Eigen::Vector3d& r_itrf_m, const Eigen::Vector3d& e_itrf,
                                             std::span<double> dc, std::span<double> ds)>;

/// A spherical-harmonic gradient basis of some degree.
struct GradientBasis {
  int max_degree = 0;
  ProjectedGradient projected;
  /// The same basis to a lower degree (cheaper per point: the cost grows as degree^2);
  /// empty when the basis cannot make one (then the full one serves).
  std::function<GradientBasis(int degree)> truncated;
};

/// The program's basis: gravity::BasisGradient of degree nmax for GM and R (shared, thread-safe).
GradientBasis gravity_basis(double gm_m3_s2, double radius_m, int nmax);

/// The static part of an ICGEM model as the recovery's reference field.
Coefficients reference_from_icgem(const gravity::IcgemModel& model);

/// The recovery's reference for an orbit: the field the orbit saw, in the form a solution
/// over the orbit's span estimates. Orbit with gravity_time_variable "interpolated": the
/// mean of the model's coefficients over [epoch + t_first, epoch + t_last]
/// (IcgemModel::mean_over_mjd_tt; differs from the mean of the orbit's interpolated
/// coefficients by at most the interpolation bound, gravity::TimeVariableField); "epoch": the
/// coefficients at the epoch; "none", or a file without the epoch or the attribute: the
/// static part (reference_from_icgem). `how` receives a one-line description.
struct Reference {
  Coefficients field;
  std::string how;  ///< e.g. "mean over MJD 54473.0008 .. 54503.0008 (TT)"
};
Reference reference_for_orbit(const gravity::IcgemModel& model, const PairOrbit& orbit);

enum class FunctionalModel { gradient_only, with_centrifugal };
std::string to_string(FunctionalModel m);

/// The centrifugal term rdot_AB . edot_AB at one epoch [m/s^2] from inertial r and v.
double centrifugal_term(const Eigen::Vector3d& r_ab_m, const Eigen::Vector3d& v_ab_m_s);

/// The rows [first, first + count) of the design matrix, count x params.size(), column-major,
/// with `last_column` (count values, e.g. the observations) appended as one more column when
/// it is not empty. [m/s^2 per unit coefficient]
Eigen::MatrixXd design_rows(const GradientBasis& basis, const Parameters& params, const PairOrbit& orbit,
                            std::size_t first, std::size_t count, std::span<const double> last_column = {});

/// A reusable workspace for design_rows(): keeps its matrix between batches so that the
/// assembly does not allocate (and page-fault) tens of MB per batch.
class DesignRows {
 public:
  DesignRows(const GradientBasis& basis, const Parameters& params, const PairOrbit& orbit);
  /// Same as design_rows(); the reference stays valid until the next call.
  const Eigen::MatrixXd& compute(std::size_t first, std::size_t count, std::span<const double> last_column = {});

 private:
  const GradientBasis& basis_;
  const Parameters& params_;
  const PairOrbit& orbit_;
  std::vector<std::size_t> index_;
  std::vector<char> sine_;
  std::vector<double> dc_, ds_, work_c_, work_s_, tile_;
  Eigen::MatrixXd a_;
};

/// The line-of-sight basis of one epoch, e_AB . (grad basis(r_B) - grad basis(r_A)), by tri
/// index for degrees 0..the basis degree (e_AB and r Earth-fixed), and its contraction with
/// coefficients: the observations' gradient term (synthesise) and the background's (lib/background).
class LineOfSightBasis {
 public:
  explicit LineOfSightBasis(int degree);
  void compute(const GradientBasis& basis, const Eigen::Vector3d& r_a_itrf_m, const Eigen::Vector3d& r_b_itrf_m);
  /// Sum over degrees lo..hi of c, s (tri order) times the differences, accumulated in extended
  /// precision (x87 long double) and rounded once: the noise-free observation is then the
  /// design row times the coefficients to within half an ulp of the result, instead of the
  /// ~sqrt(terms) ulps of the C20-dominated terms of a double sum (which limit an
  /// ill-conditioned noise-free recovery, docs/gfr.md "Accuracy"). [m/s^2]
  double contract(std::span<const double> c, std::span<const double> s, int lo, int hi) const;

 private:
  std::vector<double> dc_, ds_, work_c_, work_s_;
};

/// The epochs [first, last) of n that this rank of comm takes: a contiguous share.
std::pair<std::size_t, std::size_t> my_epochs(std::size_t n, const parallel::Comm& comm);

/// What the adjustment sees: reduced observations and what went into them.
struct Observations {
  std::vector<double> l_m_s2;           ///< reduced observation per epoch [m/s^2]
  std::vector<double> signal_m_s2;      ///< gradient term of the reference field (all degrees) [m/s^2]
  std::vector<double> centrifugal_m_s2; ///< centrifugal term (zero for gradient_only) [m/s^2]
  std::vector<double> noise_m_s2;       ///< noise added [m/s^2]
  /// What the background models get wrong: the truth's gravitation minus the background's,
  /// e_AB . (g(r_B) - g(r_A)) per epoch (background/background.hpp), added to l; empty when the
  /// background is the truth [m/s^2]
  std::vector<double> background_m_s2;
  /// l reduced also by the reference's degrees above model_degree (taken as known by the
  /// solutions before the last, Settings::model_degree); empty when model_degree >= the
  /// parameters' degree [m/s^2]
  std::vector<double> l_model_m_s2;
  int model_degree = 0;                 ///< highest unknown degree in l_model_m_s2 [1]
  FunctionalModel model = FunctionalModel::with_centrifugal;
};

/// Synthesises the closed-loop observations from the reference field (truncated to the
/// basis degree) at the orbit's epochs, adds `noise` (empty: none), and reduces them by the
/// centrifugal term (with_centrifugal) and by the reference's degrees below
/// params.min_degree() (treated as known); with model_degree below params.max_degree() also
/// l_model_m_s2, further reduced by the degrees above model_degree. `background` (empty: none),
/// what the background models get wrong per epoch, is added to both as the noise is: the
/// observations are then the truth's reduced by the background. Epochs are shared out over
/// comm's ranks and the result is the same on every rank.
Observations synthesise(const GradientBasis& basis, const Parameters& params, const Coefficients& reference,
                        const PairOrbit& orbit, const std::vector<double>& noise, FunctionalModel model,
                        const parallel::Comm& comm, int model_degree = -1, const std::vector<double>& background = {});

}  // namespace graceloop::gfr
