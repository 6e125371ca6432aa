#include "gravity/signal.hpp"

#include <erfa.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace graceloop::gravity {

namespace {
/// MJD of 0 h on the first day of a month (eraCal2jd: Gregorian calendar).
double month_start_mjd(int year, int month) {
  double mjd0 = 0, mjd = 0;
  const int status = eraCal2jd(year + (month - 1) / 12, (month - 1) % 12 + 1, 1, &mjd0, &mjd);
  GRACELOOP_REQUIRE(status == 0, "eraCal2jd refused year " + std::to_string(year));
  return mjd;
}
}  // namespace

int calendar_year_of_mjd(double mjd) {
  int y = 0, m = 0, d = 0;
  double fd = 0;
  GRACELOOP_REQUIRE(eraJd2cal(2400000.5, mjd, &y, &m, &d, &fd) == 0, "eraJd2cal refused MJD " + std::to_string(mjd));
  return y;
}

std::vector<double> monthly_signal_degree_rms_m(const IcgemModel& model, int year, int max_degree) {
  const Coefficients annual = model.mean_over_mjd_tt(month_start_mjd(year, 1), month_start_mjd(year, 13));
  const int degree = std::min(max_degree, annual.degree);
  std::vector<double> sum(static_cast<std::size_t>(max_degree) + 1, 0.0);
  for (int k = 1; k <= 12; ++k) {
    const Coefficients month = model.mean_over_mjd_tt(month_start_mjd(year, k), month_start_mjd(year, k + 1));
    for (int n = 0; n <= degree; ++n)
      for (int m = 0; m <= n; ++m) {
        const double dc = month.cnm(n, m) - annual.cnm(n, m), ds = month.snm(n, m) - annual.snm(n, m);
        sum[static_cast<std::size_t>(n)] += dc * dc + ds * ds;
      }
  }
  for (double& v : sum) v = annual.radius_m * std::sqrt(v / 12.0);
  return sum;
}

}  // namespace graceloop::gravity
