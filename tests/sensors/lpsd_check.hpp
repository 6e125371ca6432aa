// The spectral check the noise tests share: a generated series' LPSD against a target ASD.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "spectra/lpsd.hpp"

namespace graceloop::sensors::lpsd_check {

/// Expects the LPSD of `y` (sampling dt, J = 60 frequencies over 1e-4..0.1 Hz, K_des = 30)
/// within 10 % of `asd`, each check averaging the PSD ratio over 4 neighbouring frequencies to
/// tame the estimator's scatter (~1/sqrt(K) per frequency, ~5 % in ASD after the averaging):
/// a shaping error of 10 % in ASD fails it.
inline void expect_lpsd_follows(const std::vector<double>& y, double dt, const std::function<double(double)>& asd) {
  spectra::LpsdOptions opt;
  opt.f_min_hz = 1e-4;
  opt.f_max_hz = 0.1;
  opt.frequencies = 60;
  opt.averages = 30;
  const spectra::Spectrum s = spectra::lpsd(y, dt, opt);
  ASSERT_GE(s.psd.size(), 4u);
  for (std::size_t i = 0; i + 4 <= s.psd.size(); i += 4) {
    double ratio = 0;
    for (std::size_t k = i; k < i + 4; ++k) ratio += s.psd[k] / std::pow(asd(s.frequency_hz[k]), 2);
    EXPECT_NEAR(std::sqrt(ratio / 4), 1.0, 0.10) << "at " << s.frequency_hz[i] << " Hz";
  }
}

}  // namespace graceloop::sensors::lpsd_check
