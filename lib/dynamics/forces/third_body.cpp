// The Sun and the Moon as point masses (kinds "sun" and "moon"), Montenbruck & Gill 2000
// eq. 3.37, the direct and the indirect term:
//   a = GM_b [ (s - r)/|s - r|^3 - s/|s|^3 ],
// s the body's geocentric position from the tabulated ephemeris (the instant's, ephemeris::SunMoonTable).
#include "core/constants.hpp"
#include "dynamics/force_term.hpp"

namespace graceloop::dynamics {

namespace {

Eigen::Vector3d third_body(const Eigen::Vector3d& r, const Eigen::Vector3d& s, double gm) {
  Eigen::Vector3d d = s - r;
  double dn = d.norm(), sn = s.norm();
  return gm * (d / (dn * dn * dn) - s / (sn * sn * sn));
}

enum class Body { sun, moon };

class ThirdBody final : public ForceTerm {
 public:
  explicit ThirdBody(Body body) : body_(body) {}
  std::string_view name() const override { return body_ == Body::sun ? "sun" : "moon"; }
  std::array<ForceContribution, 2> at(const PairInstant& x) const override {
    const Eigen::Vector3d& s = body_ == Body::sun ? x.r_sun_gcrf_m : x.r_moon_gcrf_m;
    const double gm = body_ == Body::sun ? constants::gm_sun_m3_s2 : constants::gm_moon_m3_s2;
    std::array<ForceContribution, 2> c;
    for (int k = 0; k < 2; ++k) c[k].a_gcrf_m_s2 = third_body(x.satellites[k].r_gcrf_m, s, gm);
    return c;
  }

 private:
  Body body_;
};

template <Body body>
ForceDescription read(const config::Node& n) {
  const bool on = n.get<bool>("enabled", true, "", body == Body::sun ? "Sun's attraction on" : "Moon's attraction on");
  if (!on) return {};
  return {[](const ForceBuildContext&) -> std::unique_ptr<const ForceTerm> { return std::make_unique<ThirdBody>(body); }, {}, std::nullopt};
}

}  // namespace

ForceKind sun_kind() { return {"sun", "Sun as a point mass (direct and indirect term)", "", read<Body::sun>}; }
ForceKind moon_kind() { return {"moon", "Moon as a point mass (direct and indirect term)", "", read<Body::moon>}; }

}  // namespace graceloop::dynamics
