// LPSD: spectral density on a logarithmic frequency axis (Troebs & Heinzel 2006,
// Measurement 39:120, "Improved spectrum estimation from digitized time series on a
// logarithmic frequency axis"). For each of J log-spaced frequencies f_j the segment length
// L_j is chosen individually (sec. 3 of Leipner et al.): the desired resolution
// r'_j = f_j (exp(g/(J-1)) - 1), g = ln(f_max/f_min), is used when it still allows K_des
// averages (r_min = fs/N (1 + (1 - xi)(K_des - 1)), xi the overlap), otherwise the compromise
// r''_j = sqrt(r'_j r_min); L_j = round(fs/r_j). The periodogram is evaluated at the
// (non-integer) bin m_j = f_j L_j / fs by a single-frequency DFT of each overlapping,
// linearly detrended, Hann-windowed segment, and normalised per frequency with that segment's
// own window sum: PSD = 2 <|X|^2> / (fs S2) (eq. 13 of Leipner et al.).
//
// Choice of ours (not in Leipner et al.): the bin m_j is kept >= bins_min (default 4) so that the
// Hann main lobe (+-2 bins) never reaches DC; this sets the default f_min = bins_min fs/N.
#pragma once

#include <vector>

#include "spectra/spectrum.hpp"

namespace graceloop::spectra {

struct LpsdOptions {
  double f_min_hz = 0;      ///< lowest frequency [Hz]; 0: bins_min * fs / N
  double f_max_hz = 0;      ///< highest frequency [Hz]; 0: the Nyquist frequency fs/2
  int frequencies = 200;    ///< J, number of frequencies [1]
  int averages = 100;       ///< K_des, desired number of averages [1]
  double overlap = 0.5;     ///< xi, segment overlap fraction [1], in [0, 1)
  double bins_min = 4.0;    ///< smallest bin number m_j allowed [1]
};

/// LPSD of x sampled every sampling_s seconds (PreconditionError on bad options; the
/// command checks user input first).
Spectrum lpsd(const std::vector<double>& x, double sampling_s, const LpsdOptions& options);

}  // namespace graceloop::spectra
