// A time-variable signal reference for degree-RMS figures: the size of a month's gravity
// signal that a monthly solution must resolve, from the time-variable terms of an ICGEM model.
//
// Leipner et al. draw the mean monthly HIS signal (hydrology, ice, solid Earth of the ESA
// Earth System Model; Dobslaw et al. 2015) as the line below which a mission recovers the
// time-variable field. That model is not available offline; this is a proxy of the same
// measure from what a .gfc model with trend, annual and semi-annual terms holds (EIGEN-6S:
// to degree 50): for the 12 calendar months of a year, the monthly mean of the coefficients
// minus their mean over the year, as geoid-height degree RMS, RMS over the months:
//
//   sigma_n = R sqrt( (1/12) sum_k sum_m [(Cbar_k,nm - Cbar_nm)^2 + (Sbar_k,nm - Sbar_nm)^2] )
//
// The model's periodic terms are fitted to a decade of GRACE/LAGEOS monthly solutions, so
// the proxy holds the large-scale seasonal cycle and trends only: no sub-seasonal or
// interannual variability, nothing above the model's time-variable degree (zero there).
// It is therefore below the ESM's HIS signal, most so at high degrees (docs/report.md).
#pragma once

#include <vector>

#include "gravity/icgem.hpp"

namespace graceloop::gravity {

/// sigma_n above [m] for n = 0..max_degree, for the calendar year `year` (month boundaries
/// at 0 h TT of the 1st). Zero for degrees without time-variable terms.
std::vector<double> monthly_signal_degree_rms_m(const IcgemModel& model, int year, int max_degree);

/// The calendar year (Gregorian) of an MJD.
int calendar_year_of_mjd(double mjd);

}  // namespace graceloop::gravity
