#include "atmosphere/harris_priester.hpp"


#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "frames/geodetic.hpp"

namespace graceloop::atmosphere {

namespace {

/// Montenbruck & Gill 2000, Table 3.8 (Harris-Priester coefficients for mean solar activity):
/// height [km], minimum and maximum density [g/km^3].
struct Row {
  double h_km, rho_min, rho_max;
};
constexpr Row kTable[] = {
    {100, 497400.0, 497400.0}, {120, 24900.0, 24900.0},   {130, 8377.0, 8710.0},     {140, 3899.0, 4059.0},
    {150, 2122.0, 2215.0},     {160, 1263.0, 1344.0},     {170, 800.8, 875.8},       {180, 528.3, 601.0},
    {190, 361.7, 429.7},       {200, 255.7, 316.2},       {210, 183.9, 239.6},       {220, 134.1, 185.3},
    {230, 99.49, 145.5},       {240, 74.88, 115.7},       {250, 57.09, 93.08},       {260, 44.03, 75.55},
    {270, 34.30, 61.82},       {280, 26.97, 50.95},       {290, 21.39, 42.26},       {300, 17.08, 35.26},
    {320, 10.99, 25.11},       {340, 7.214, 18.19},       {360, 4.824, 13.37},       {380, 3.274, 9.955},
    {400, 2.249, 7.492},       {420, 1.558, 5.684},       {440, 1.091, 4.355},       {460, 0.7701, 3.362},
    {480, 0.5474, 2.612},      {500, 0.3916, 2.042},      {520, 0.2819, 1.605},      {540, 0.2042, 1.267},
    {560, 0.1488, 1.005},      {580, 0.1092, 0.7997},     {600, 0.08070, 0.6390},    {620, 0.06012, 0.5123},
    {640, 0.04519, 0.4121},    {660, 0.03430, 0.3325},    {680, 0.02632, 0.2691},    {700, 0.02043, 0.2185},
    {720, 0.01607, 0.1779},    {740, 0.01281, 0.1452},    {760, 0.01036, 0.1190},    {780, 0.008496, 0.09776},
    {800, 0.007069, 0.08059},  {840, 0.004680, 0.05741},  {880, 0.003200, 0.04210},  {920, 0.002210, 0.03130},
    {960, 0.001560, 0.02360},  {1000, 0.001150, 0.01810},
};
constexpr int kRows = static_cast<int>(sizeof(kTable) / sizeof(kTable[0]));
constexpr double kGramPerKm3 = 1.0e-12;  // 1 g/km^3 in kg/m^3

/// Index i of the table interval [h_i, h_{i+1}] holding h (100 <= h <= 1000).
int interval(double h_km) {
  GRACELOOP_REQUIRE(std::isfinite(h_km) && h_km >= HarrisPriester::min_height_km,
                    "Harris-Priester height must be >= 100 km, got " + std::to_string(h_km));
  int lo = 0, hi = kRows - 1;
  while (hi - lo > 1) {
    const int k = (lo + hi) / 2;
    if (kTable[k].h_km > h_km) hi = k; else lo = k;
  }
  return lo;
}

/// Exponential interpolation rho(h) = rho_i exp((h_i - h)/H), H = (h_i - h_{i+1}) / ln(rho_{i+1}/rho_i).
double interpolate(double h_km, double Row::*column) {
  if (h_km > HarrisPriester::max_height_km) return 0.0;
  const int i = interval(h_km);
  const Row &a = kTable[i], &b = kTable[i + 1];
  const double scale_km = (a.h_km - b.h_km) / std::log(b.*column / a.*column);
  return a.*column * std::exp((a.h_km - h_km) / scale_km) * kGramPerKm3;
}

}  // namespace

HarrisPriester::HarrisPriester(double n, double lag_deg) : n_(n), lag_deg_(lag_deg) {
  if (!(n > 0 && std::isfinite(n))) throw InputError({"", 0, "harris_priester.n"}, "exponent n must be > 0, got " + std::to_string(n));
  cos_lag_ = std::cos(lag_deg * std::numbers::pi / 180.0);
  sin_lag_ = std::sin(lag_deg * std::numbers::pi / 180.0);
}

double HarrisPriester::rho_min_kg_m3(double height_km) const { return interpolate(height_km, &Row::rho_min); }
double HarrisPriester::rho_max_kg_m3(double height_km) const { return interpolate(height_km, &Row::rho_max); }

Eigen::Vector3d HarrisPriester::bulge_direction(const Eigen::Vector3d& sun) const {
  // e_b = (cos d cos(a + lag), cos d sin(a + lag), sin d) with the Sun's right ascension a
  // and declination d: a rotation of the Sun's direction by +lag about z.
  const Eigen::Vector3d e = sun.normalized();
  return {cos_lag_ * e.x() - sin_lag_ * e.y(), sin_lag_ * e.x() + cos_lag_ * e.y(), e.z()};
}

HarrisPriesterResult HarrisPriester::density(const Eigen::Vector3d& r_m, const Eigen::Vector3d& sun, double height_km) const {
  GRACELOOP_REQUIRE(r_m.norm() > 0 && sun.norm() > 0, "position and Sun direction must be non-zero");
  HarrisPriesterResult out;
  out.rho_min_kg_m3 = rho_min_kg_m3(height_km);
  out.rho_max_kg_m3 = rho_max_kg_m3(height_km);
  out.cos_psi = std::clamp(r_m.normalized().dot(bulge_direction(sun)), -1.0, 1.0);
  // cos^n(psi/2) = ((1 + cos psi)/2)^(n/2)
  const double weight = std::pow(0.5 * (1.0 + out.cos_psi), 0.5 * n_);
  out.rho_kg_m3 = out.rho_min_kg_m3 + (out.rho_max_kg_m3 - out.rho_min_kg_m3) * weight;
  return out;
}

HarrisPriesterResult HarrisPriester::density(const Eigen::Vector3d& r_m, const Eigen::Vector3d& sun) const {
  return density(r_m, sun, frames::to_geodetic(r_m).height_m / 1000.0);
}

}  // namespace graceloop::atmosphere
