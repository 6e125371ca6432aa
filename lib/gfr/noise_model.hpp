// The estimators behind the recovery's stochastic models (each model is one file under
// lib/gfr/stochastic_models/, behind gfr/stochastic_model.hpp): where the decorrelation filter
// of each iteration comes from, the per-arc empirical parameters eliminated with it, and the
// spectra that show how well a model describes the noise (docs/gfr.md, "Stochastic models").
//
//   paper   Leipner et al.'s recipe (after Koch 2010): biased autocovariance
//           r_k = 1/N sum v_n v_{n+k} of the post-fit residuals, untapered, pooled over arcs.
//           Known bias: for noise whose variance lies at periods near the arc length (the
//           SGRS 1/f^2 ASD below 1 mHz) the estimator's factor (1 - k/N) puts a kink at lag 0,
//           the rectangular window's leakage, a spurious red term of PSD ~ 4 dt r_0 / N /
//           (2 pi f dt)^2 that lies 25-140x (ASD) above the true noise in the gravity band.
//   welch   (default) Hann-tapered lagged products per arc,
//           r_k = sum_arcs sum_n (w v)_n (w v)_{n+k} / sum_arcs sum_n w_n^2,
//           the inverse Fourier transform of Welch's averaged modified periodogram with one
//           Hann-windowed segment per arc (Welch 1967; Percival & Walden 1993, sec. 6.17):
//           the taper's side lobes fall as f^-3 in amplitude, faster than the noise rises, so
//           the red leakage is gone. The residuals are those after the per-arc polynomial.
//   budget  the instrument budgets' PSD (LRI plus both accelerometers projected on the line of
//           sight, from the noise file's target ASDs) as the a-priori covariance: the optimal
//           reference; fixed, so one solution suffices.
//
// Per-arc empirical parameters (ArcWeighting): a Legendre polynomial of degree d in time per
// arc (bias, bias + drift), co-estimated with the coefficients and eliminated arc by arc from
// the normal equations (N -= C D^-1 C^T, the Schur complement; e.g. GROOPS's arc-related
// parameters): they carry the noise at periods near and beyond the arc length that no
// short-lag model of order p can, and count in the redundancy of sigma0. Low-degree gravity
// fields per arc (gfr/arc_fields.hpp) join them as further arc parameters.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gfr/stochastic.hpp"

namespace graceloop::gfr {

class ArcFieldDesign;  // gfr/arc_fields.hpp

/// A one-sided noise PSD known a priori, tabulated on increasing frequencies, log-log
/// interpolated, held flat below `floor_hz` (as the noise generator holds its target).
struct NoisePsd {
  std::vector<double> frequency_hz;  ///< [Hz], increasing, > 0
  std::vector<double> psd;           ///< [(m/s^2)^2/Hz], > 0
  double floor_hz = 0;               ///< the PSD is flat below this [Hz] (0: the first frequency)
  bool empty() const { return frequency_hz.empty(); }
  /// The PSD at f >= 0 [(m/s^2)^2/Hz]; flat outside the table.
  double at(double f_hz) const;
};

/// Hann-tapered lagged products pooled over arcs (the `welch` estimator above), r_0..r_max_lag. [unit^2]
std::vector<double> tapered_autocovariance(std::span<const double> v, const std::vector<std::size_t>& arcs, int max_lag);

/// r_k = integral_0^{f_N} S(f) cos(2 pi f k dt) df, k = 0..max_lag, by an inverse real FFT on a
/// grid of spacing <= floor/64 (FFTW); accurate to ~1e-3 relative for the budgets here. [unit^2]
std::vector<double> autocovariance_from_psd(const NoisePsd& psd, double sampling_s, int max_lag);

/// The one-sided PSD of a filter's AR model times `variance`: variance 2 dt E_p / |1 - sum_j a_j
/// e^{-2 pi i f j dt}|^2 (E_p of the normalised autocovariance the filter came from). [unit^2/Hz]
std::vector<double> filter_psd(const PredictionErrorFilter& filter, double variance, double sampling_s,
                               std::span<const double> frequency_hz);

/// Welch PSD of the residuals with one Hann segment per arc (mean removed), averaged over the
/// arcs, then averaged over the FFT bins nearest to each of `frequency_hz` (bins between the
/// geometric midpoints of neighbouring axis points; the nearest bin where none falls). [unit^2/Hz]
std::vector<double> arc_welch_psd(std::span<const double> v, const std::vector<std::size_t>& arcs, double sampling_s,
                                  std::span<const double> frequency_hz);

/// The FFT length for the periodograms of arcs: the power of two >= 2 x the longest arc, so
/// that the inverse DFT of a zero-padded periodogram gives the lagged products without wrap.
long periodogram_length(const std::vector<std::size_t>& arcs, std::size_t samples);

/// The Hann-tapered periodogram of the arcs, zero-padded to m, summed over arcs and divided by
/// sum_arcs sum w^2: P_j, j = 0..m/2, whose inverse DFT is tapered_autocovariance(). [unit^2]
std::vector<double> tapered_periodogram(std::span<const double> v, const std::vector<std::size_t>& arcs, long m);

/// r_0..r_max_lag = (1/m) sum_j P_j e^{2 pi i j k / m} of a (real, even) periodogram (FFTW c2r). [unit^2]
std::vector<double> autocovariance_from_periodogram(const std::vector<double>& p, long m, int max_lag);

/// The noise's autocovariance from post-fit residuals corrected for what the solution absorbed,
/// frequency by frequency: with R the residuals' tapered periodogram, A the mean periodogram of
/// the absorbed-noise draws A delta (delta ~ N(0, sigma0^2 N^-1) under the current weighting)
/// and M the current model's (sigma0^2 times the filter's AR PSD), rho = A / M is the fraction
/// of the noise the solution absorbs at that frequency, independent of the model's level in
/// expectation (E[v v^T] = C - A N^-1 A^T for P = C^-1, so E[R] = (1 - rho) S); S = R / (1 - rho),
/// rho smoothed over +-16 bins and capped at 0.9. Returns r_0..r_max_lag of S. [unit^2]
std::vector<double> redundancy_corrected_autocovariance(std::span<const double> residuals,
                                                        const std::vector<std::vector<double>>& absorbed_draws,
                                                        const PredictionErrorFilter& model, double model_variance,
                                                        double sampling_s, const std::vector<std::size_t>& arcs,
                                                        int max_lag);

/// P of the recovery, arc by arc: the prediction-error filter W (P = W^T W) with the arc's own
/// parameters eliminated, a Legendre polynomial of degree `polynomial_degree` in time (-1:
/// none) and, when given, a low-degree gravity field (`fields`), so that the effective weight
/// of an arc is W^T (I - Q) W with Q the projector on the whitened arc columns W B,
/// B = [polynomial | field columns].
class ArcWeighting {
 public:
  ArcWeighting(PredictionErrorFilter filter, int polynomial_degree, std::shared_ptr<const ArcFieldDesign> fields = nullptr);
  const PredictionErrorFilter& filter() const { return filter_; }
  int polynomial_degree() const { return degree_; }
  /// The per-arc fields' design (null: none).
  const std::shared_ptr<const ArcFieldDesign>& fields() const { return fields_; }
  /// Polynomial coefficients per arc: degree + 1 (0 without polynomial).
  int polynomial_parameters() const { return degree_ + 1; }
  /// Field coefficients per arc (0 without fields).
  int field_parameters() const;
  /// Parameters per arc: the polynomial's, then the field's.
  int arc_parameters() const { return polynomial_parameters() + field_parameters(); }

  /// Rows [first, first + count) of the arc [lo, hi) of the polynomial design matrix:
  /// P_j(tau), tau = 2 (i - lo) / (hi - lo - 1) - 1, j = 0..degree (count x polynomial_parameters()).
  Eigen::MatrixXd polynomial_rows(std::size_t lo, std::size_t hi, std::size_t first, std::size_t count) const;
  /// Rows [first, first + count) of the arc [lo, hi) of B = [polynomial | field columns]
  /// (count x arc_parameters()); epochs are indices of the pair's orbit.
  Eigen::MatrixXd arc_rows(std::size_t lo, std::size_t hi, std::size_t first, std::size_t count) const;

  struct ArcFit {
    Eigen::VectorXd parameters;  ///< the arc's parameters y: polynomial coefficients [unit of v], then field coefficients [1]
    Eigen::VectorXd variance;    ///< diag (B^T P B)^-1 of the arc alone, for P of unit variance [unit of y^2]; empty without fields
    Eigen::VectorXd whitened;    ///< (I - Q) W v: the whitened residuals after the arc's parameters [1]
    Eigen::VectorXd fitted;      ///< B y: the arc's parameters on its epochs [unit of v]
  };
  /// The arc's parameters fitted to its residuals v_arc (the arc starts at epoch `lo` of the
  /// orbit) in the metric of W.
  ArcFit fit(std::span<const double> v_arc, std::size_t lo = 0) const;
  /// P v = W^T (I - Q) W v for one arc's v (the arc starts at epoch `lo`).
  Eigen::VectorXd weight(std::span<const double> v_arc, std::size_t lo = 0) const;

 private:
  PredictionErrorFilter filter_;
  int degree_ = -1;
  std::shared_ptr<const ArcFieldDesign> fields_;
};

/// The log frequency axis of the recovery's spectra: 200 points from 1e-5 Hz to Nyquist. [Hz]
std::vector<double> spectrum_axis(double sampling_s);

}  // namespace graceloop::gfr
