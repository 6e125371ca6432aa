// Serial pieces of the recovery: unknowns and their order, the functional model, the
// temporary reference basis, settings, input files and the checks that run before heavy work.
#include <gtest/gtest.h>

#include "closed_loop.hpp"
#include "gfr/observations.hpp"
#include "gfr/recovery.hpp"
#include "reference_basis.hpp"
#include "testing/testing.hpp"

using namespace graceloop;
using namespace graceloop::gfr;

// Guards: the count of the issue (d/o 90 without degrees 0 and 1: 8,277 unknowns) and the
// documented degree-wise order C_n0, C_n1, S_n1, ...
TEST(Parameters, CountAndOrder) {
  EXPECT_EQ(Parameters(2, 90).size(), 8277);
  EXPECT_EQ(parameter_count(2, 90), 8277);
  Parameters p(2, 3);
  std::vector<std::string> expected{"C_2_0", "C_2_1", "S_2_1", "C_2_2", "S_2_2", "C_3_0", "C_3_1",
                                    "S_3_1", "C_3_2", "S_3_2", "C_3_3", "S_3_3"};
  EXPECT_EQ(p.names(), expected);
  Coefficients f = fixture::synthetic_field(3);
  auto x = p.values(f);
  Coefficients back = p.field(x, f.gm_m3_s2, f.radius_m);
  EXPECT_EQ(back.c[tri(3, 2)], f.c[tri(3, 2)]);
  EXPECT_EQ(back.s[tri(2, 1)], f.s[tri(2, 1)]);
  EXPECT_EQ(back.c[tri(0, 0)], 0.0);  // not a parameter
}

// Guards: the sign and size of the centrifugal term and of the gradient term together. On one
// circular Kepler orbit the range is constant, so rho_ddot = grad V_AB . e + rdot . edot = 0
// with the central field alone; and rdot . edot = 2 a n^2 sin(du/2) analytically (the
// relative vector rotates rigidly at the mean motion n).
TEST(FunctionalModel, KeplerPairHasZeroRangeAcceleration) {
  PairOrbit o = fixture::kepler_pair(0.01, 5.0);
  const double a = fixture::radius + 450e3, n = std::sqrt(fixture::gm / (a * a * a)), du = 200e3 / a;
  fixture::ReferenceBasis ref(fixture::gm, fixture::radius, 0);
  GradientBasis basis = ref.basis();
  for (std::size_t i = 0; i < o.size(); i += 17) {
    double c = centrifugal_term(o.r_b_gcrf_m[i] - o.r_a_gcrf_m[i], o.v_b_gcrf_m_s[i] - o.v_a_gcrf_m_s[i]);
    EXPECT_NEAR(c, 2 * a * n * n * std::sin(du / 2), 1e-12 * c);
    Eigen::Vector3d e = (o.r_b_gcrf_m[i] - o.r_a_gcrf_m[i]).normalized();
    std::vector<double> dca(1), dsa(1), dcb(1), dsb(1);
    basis.projected(o.r_a_gcrf_m[i], e, dca, dsa);
    basis.projected(o.r_b_gcrf_m[i], e, dcb, dsb);
    EXPECT_NEAR(dcb[0] - dca[0] + c, 0.0, 1e-9 * c);
  }
}

// Guards: the temporary test basis against central differences of its own potential
// (an independent check of the gradient formulas; step 1 m, tolerance from the O(h^2) error).
TEST(ReferenceBasis, GradientMatchesNumericalDerivative) {
  fixture::ReferenceBasis ref(fixture::gm, fixture::radius, 12);
  Eigen::Vector3d r(2.1e6, -4.3e6, 4.9e6);
  const double h = 1.0;
  for (auto [n, m, sine] : {std::tuple{2, 0, false}, {5, 3, true}, {12, 7, false}, {12, 12, true}, {9, 1, true}}) {
    Eigen::Vector3d g;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[k] = h;
      g[k] = (ref.potential(r + d, n, m, sine) - ref.potential(r - d, n, m, sine)) / (2 * h);
    }
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = 1;
      std::vector<double> dc(tri(13, 0)), ds(tri(13, 0));
      ref.projected(r, e, dc, ds);
      double v = sine ? ds[tri(n, m)] : dc[tri(n, m)];
      EXPECT_NEAR(v, g[k], 1e-6 * g.norm() + 1e-12) << n << "," << m << (sine ? "S" : "C") << " axis " << k;
    }
  }
}

// Guards: the recovery's design matrix kernel. gravity::BasisGradient (Cartesian solid
// harmonics) against the independent spherical-coordinate implementation of the test, at
// points of the test orbit, d/o 30, for two directions.
TEST(ReferenceBasis, AgreesWithGravityBasisGradient) {
  const int L = 30;
  fixture::ReferenceBasis ref(fixture::gm, fixture::radius, L);
  GradientBasis prod = gravity_basis(fixture::gm, fixture::radius, L);
  PairOrbit o = fixture::kepler_pair(0.1, 5.0);
  std::vector<double> c1(tri(L + 1, 0)), s1(c1.size()), c2(c1.size()), s2(c1.size());
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < o.size(); i += 97) {
    Eigen::Vector3d e = (o.r_b_itrf_m[i] - o.r_a_itrf_m[i]).normalized();
    for (const Eigen::Vector3d& dir : {e, Eigen::Vector3d(0.3, -0.5, 0.81).normalized()}) {
      ref.projected(o.r_a_itrf_m[i], dir, c1, s1);
      prod.projected(o.r_a_itrf_m[i], dir, c2, s2);
      for (std::size_t k = 0; k < c1.size(); ++k) {
        worst = std::max({worst, std::abs(c1[k] - c2[k]), std::abs(s1[k] - s2[k])});
        scale = std::max({scale, std::abs(c1[k]), std::abs(s1[k])});
      }
    }
  }
  EXPECT_LT(worst, 1e-12 * scale) << worst << " of " << scale;
}

// Guards finding 2 of issue 22: the memory of a recovery is estimated before it starts
// (N's share, row buffers, series, absorbed-noise draws) and a request that cannot fit a
// node is refused naming the key of the largest part. d/o 2000 has 4.0e6 unknowns: N alone
// is 1.3e14 B; 1000 draws over 6.3e8 epochs (ten years at 0.5 s) are 1e13 B.
TEST(Settings, MemoryEstimateRefusesWhatNoNodeHolds) {
  const Settings paper = Settings::read(config::Node::from_string("max_degree: 90\n", "s.yaml"));
  const MemoryEstimate m = estimate_memory(paper, 518401, 2);  // a month at 5 s, 2 ranks
  // The busiest rank of the 1x2 grid: process column 0 holds 33 of N's 65 column blocks of 128
  // (the ragged last one of 85 included) and w, all 8,277 rows (gfr/cost_model.hpp).
  EXPECT_DOUBLE_EQ(m.normals, 8277.0 * (32 * 128 + 85 + 1) * 8.0);
  EXPECT_DOUBLE_EQ(m.draws, 8 * (2.0 * 518401 + 2.0 * parameter_count(2, 40)) * 8.0);
  EXPECT_NO_THROW(check_memory(paper, 518401, 2, 24e9));
  auto key_of = [](const std::string& yaml, std::size_t epochs) {
    try {
      check_memory(Settings::read(config::Node::from_string(yaml, "s.yaml")), epochs, 1, 24e9);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("of memory per rank"), std::string::npos) << e.what();
      return e.where().key;
    }
    return std::string("accepted");
  };
  EXPECT_EQ(key_of("max_degree: 2000\n", 1000000), "max_degree");
  EXPECT_EQ(key_of("max_degree: 30\nabsorbed_noise_draws: 1000\n", 630000000), "absorbed_noise_draws");
  EXPECT_EQ(key_of("max_degree: 30\nabsorbed_noise_draws: 1000\niterations: 2\n", 6300000), "accepted");  // no draws made
}

// Guards: the settings keys, their defaults and the rejection of unknown keys and bad values.
TEST(Settings, ReadsKeysAndRejectsBadOnes) {
  auto node = config::Node::from_string("max_degree: 20\nfilter_order: 30\nfunctional_model: gradient_only\n", "s.yaml");
  Settings s = Settings::read(node);
  node.finish();
  EXPECT_EQ(s.max_degree, 20);
  EXPECT_EQ(s.min_degree, 2);
  EXPECT_EQ(s.filter_order, 30);
  EXPECT_EQ(s.iterations, 4);
  EXPECT_EQ(s.refinement_steps, 2);
  EXPECT_EQ(s.stochastic->name, "welch");
  EXPECT_EQ(s.arc_polynomial_degree, 1);
  EXPECT_EQ(s.absorbed_noise_draws, 8);
  // Leipner et al.'s recipe: no arc parameters unless asked for; explicit choices win.
  EXPECT_EQ(Settings::read(config::Node::from_string("stochastic_model: paper\n", "s.yaml")).arc_polynomial_degree, -1);
  EXPECT_EQ(Settings::read(config::Node::from_string("stochastic_model: paper\narc_parameters: bias\n", "s.yaml"))
                .arc_polynomial_degree, 0);
  EXPECT_EQ(Settings::read(config::Node::from_string("arc_parameters: none\n", "s.yaml")).arc_polynomial_degree, -1);
  EXPECT_THROW(Settings::read(config::Node::from_string("stochastic_model: koch\n", "s.yaml")), InputError);
  EXPECT_EQ(Settings::read(config::Node::from_string("refinement_steps: 0\n", "s.yaml")).refinement_steps, 0);
  EXPECT_THROW(Settings::read(config::Node::from_string("refinement_steps: -1\n", "s.yaml")), InputError);
  EXPECT_EQ(s.refinement_tolerance, 1e-12);
  EXPECT_EQ(Settings::read(config::Node::from_string("refinement_tolerance: 0\n", "s.yaml")).refinement_tolerance, 0.0);
  EXPECT_THROW(Settings::read(config::Node::from_string("refinement_tolerance: -1e-12\n", "s.yaml")), InputError);
  // the counts of work are bounded (issue 22): 20 iterations, 10 refinement steps, 1000 draws
  EXPECT_EQ(Settings::read(config::Node::from_string("iterations: 20\n", "s.yaml")).iterations, 20);
  EXPECT_THROW(Settings::read(config::Node::from_string("iterations: 21\n", "s.yaml")), InputError);
  EXPECT_THROW(Settings::read(config::Node::from_string("refinement_steps: 11\n", "s.yaml")), InputError);
  EXPECT_THROW(Settings::read(config::Node::from_string("absorbed_noise_draws: 1001\n", "s.yaml")), InputError);
  // per-arc fields: none by default; K within min_degree .. min(model_degree, max_degree) - 1
  EXPECT_EQ(s.arc_field_degree, 0);
  EXPECT_EQ(Settings::read(config::Node::from_string("max_degree: 30\narc_field_degree: 8\n", "s.yaml")).arc_field_degree, 8);
  for (const char* yaml : {"max_degree: 12\narc_field_degree: 12\n", "max_degree: 60\nmodel_degree: 8\narc_field_degree: 8\n",
                           "max_degree: 30\narc_field_degree: 1\n"})
    try {
      Settings::read(config::Node::from_string(yaml, "s.yaml"));
      ADD_FAILURE() << "accepted " << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("arc_field_degree"), std::string::npos) << e.what();
    }
  EXPECT_DOUBLE_EQ(s.sampling_s, 5.0);
  EXPECT_EQ(s.model, FunctionalModel::gradient_only);
  auto bad = config::Node::from_string("max_degree: 20\nfunctional_model: sideways\n", "s.yaml");
  try {
    Settings::read(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("functional_model"), std::string::npos) << e.what();
  }
  auto unknown = config::Node::from_string("max_degre: 20\n", "s.yaml");
  Settings::read(unknown);
  EXPECT_THROW(unknown.finish(), InputError);
  auto order = config::Node::from_string("max_degree: 20\nmin_degree: 5\n", "s.yaml");
  EXPECT_THROW(Settings::read(order), InputError);
}

// Guards: orbit and noise files round-trip through the documented layout, and noise on other
// epochs than the orbit (different span or rate) is an InputError naming both files.
TEST(Inputs, FilesRoundTripAndMismatchedEpochsFail) {
  auto dir = test::temp_dir("gfr_inputs");
  PairOrbit o = fixture::kepler_pair(0.02, 5.0);
  write_pair_orbit((dir / "orbit.h5").string(), o);
  PairOrbit back = read_pair_orbit((dir / "orbit.h5").string(), true);
  ASSERT_EQ(back.size(), o.size());
  EXPECT_EQ(back.r_b_itrf_m[10], o.r_b_itrf_m[10]);
  EXPECT_EQ(back.v_a_gcrf_m_s[3], o.v_a_gcrf_m_s[3]);

  NoiseSeries noise;
  noise.t_tt_s = o.t_tt_s;
  noise.lri_m_s2.assign(o.size(), 1e-10);
  noise.acc_a_srf_m_s2.assign(o.size(), Eigen::Vector3d(1e-11, 0, 0));
  write_noise((dir / "noise.h5").string(), noise);
  NoiseSeries nb = read_noise((dir / "noise.h5").string());
  // SRF noise needs the attitudes: without them the projection is refused, naming the orbit file.
  EXPECT_THROW(line_of_sight_noise(back, nb), InputError);
  // A's SRF is GCRF turned 90 deg about z (SRF x = GCRF y): the noise along SRF x lies along
  // GCRF y, so its line-of-sight part is 1e-11 e_y (hand-derived), B's attitude is irrelevant.
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()));
  o.q_a_srf_gcrf.assign(o.size(), turn);
  o.q_b_srf_gcrf.assign(o.size(), Eigen::Quaterniond::Identity());
  write_pair_orbit((dir / "orbit.h5").string(), o);
  back = read_pair_orbit((dir / "orbit.h5").string(), true);
  ASSERT_EQ(back.q_a_srf_gcrf.size(), o.size());
  auto los = line_of_sight_noise(back, nb);
  Eigen::Vector3d e = (o.r_b_gcrf_m[5] - o.r_a_gcrf_m[5]).normalized();
  EXPECT_NEAR(los[5], 1e-10 - 1e-11 * e.y(), 1e-24);

  NoiseSeries other_rate = nb;
  for (std::size_t i = 0; i < other_rate.t_tt_s.size(); ++i) other_rate.t_tt_s[i] = 10.0 * static_cast<double>(i);
  EXPECT_THROW(check_same_epochs(back, other_rate), InputError);
  NoiseSeries shorter = nb;
  shorter.t_tt_s.pop_back();
  try {
    check_same_epochs(back, shorter);
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("span"), std::string::npos) << err.what();
  }
  // A dataset missing from the orbit file (here: a noise file, which has no time dataset but
  // the attribute sampling_s, read as an orbit) names the file and the dataset.
  try {
    (void)read_pair_orbit((dir / "noise.h5").string(), false);
    FAIL() << "a noise file was read as an orbit file";
  } catch (const InputError& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("noise.h5"), std::string::npos) << what;
    EXPECT_NE(what.find("key '/time/t_tt_s': dataset missing"), std::string::npos) << what;
  }
}

// Guards the recovery's reference time (docs/gfr.md "Reference field"): the orbit file's
// epoch and gravity mode round-trip, and the reference is the model's mean over the orbit's
// span for an orbit with interpolated time-variable gravity (over a short span: the value at
// the middle of the span), the coefficients at the epoch for an orbit with the field held
// there, and the static part when the file does not say (older orbit files).
TEST(Inputs, ReferenceFollowsTheOrbitsGravityTime) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const auto model = gravity::IcgemModel::read(test::data().file("gravity/eigen-6s.gfc"), 20);
  auto dir = test::temp_dir("gfr_reference_time");
  PairOrbit o = fixture::kepler_pair(0.02, 5.0);
  const Reference unknown = reference_for_orbit(model, o);
  EXPECT_EQ(unknown.field.c[tri(2, 0)], model.static_part().cnm(2, 0));
  o.epoch_mjd_tt = 54473.0008;
  o.gravity_time_variable = "interpolated";
  write_pair_orbit((dir / "orbit.h5").string(), o);
  const PairOrbit back = read_pair_orbit((dir / "orbit.h5").string(), false);
  ASSERT_TRUE(back.epoch_mjd_tt);
  EXPECT_EQ(*back.epoch_mjd_tt, 54473.0008);
  EXPECT_EQ(back.gravity_time_variable, "interpolated");
  const double begin = 54473.0008 + o.t_tt_s.front() / 86400.0, end = 54473.0008 + o.t_tt_s.back() / 86400.0;
  const Reference mean = reference_for_orbit(model, back);
  EXPECT_EQ(mean.field.c[tri(2, 0)], model.mean_over_mjd_tt(begin, end).cnm(2, 0));
  EXPECT_NE(mean.field.c[tri(2, 0)], model.static_part().cnm(2, 0));
  EXPECT_NE(mean.how.find("mean"), std::string::npos) << mean.how;
  // over the short span (0.02 d) the mean is the value at the middle (curvature term
  // C'' L^2/24 ~ 1e-18) and differs from the value at the start
  const double mid = model.at_epoch_mjd_tt(0.5 * (begin + end)).cnm(2, 0);
  EXPECT_NEAR(mean.field.c[tri(2, 0)], mid, 5e-18);
  EXPECT_GT(std::abs(model.at_epoch_mjd_tt(begin).cnm(2, 0) - mid), 1e-16);
  PairOrbit held = back;
  held.gravity_time_variable = "epoch";
  EXPECT_EQ(reference_for_orbit(model, held).field.c[tri(2, 0)], model.at_epoch_mjd_tt(54473.0008).cnm(2, 0));
}

// Guards: the checks that must fail before the heavy work: degree above the reference's,
// sampling different from the orbit's, fewer observations than unknowns.
TEST(Inputs, ChecksBeforeHeavyWork) {
  PairOrbit o = fixture::kepler_pair(0.05, 5.0);  // 864 epochs
  auto node = config::Node::from_string("max_degree: 20\n", "gfr.yaml");
  Settings s = Settings::read(node);
  EXPECT_NO_THROW(check_inputs(s, o, 20, "ref.gfc"));
  try {
    check_inputs(s, o, 15, "ref.gfc");
    FAIL();
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("max_degree"), std::string::npos) << m;
    EXPECT_NE(m.find("ref.gfc"), std::string::npos) << m;
  }
  Settings s10 = s;
  s10.sampling_s = 10;
  EXPECT_THROW(check_inputs(s10, o, 20, "ref.gfc"), InputError);
  Settings s30 = s;
  s30.max_degree = 30;  // 957 unknowns > 864 observations
  try {
    check_inputs(s30, o, 40, "ref.gfc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more observations than unknowns"), std::string::npos) << e.what();
  }
}

// Guards issue 22: the checks a campaign runs before any stage (check_request, on the
// scenario's planned epochs) refuse an arc length that is not a multiple of the sampling and a
// degree whose unknowns the span's observations cannot determine, at the key and naming the
// highest degree they support: 0.5 d at 5 s is 8641 epochs, (91 + 1)^2 - 4 = 8460 unknowns
// fit, (92 + 1)^2 - 4 = 8645 do not.
TEST(Inputs, RequestCheckedBeforeTheOrbitExists) {
  EXPECT_EQ(highest_supported_degree(8641, 2), 91);
  EXPECT_EQ(highest_supported_degree(8461, 2), 91);
  EXPECT_EQ(highest_supported_degree(8460, 2), 90);
  const ObservationPlan plan{8641, 5.0, "the scenario's output_step_s", "the scenario's span"};
  auto message = [&plan](const std::string& yaml) {
    try {
      check_request(Settings::read(config::Node::from_string(yaml, "gfr.yaml")), plan, 240, "ref.gfc");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message("max_degree: 91\narc_length_s: 1800\nfilter_order: 10\n"), "");
  const std::string degree = message("max_degree: 92\narc_length_s: 1800\nfilter_order: 10\n");
  EXPECT_NE(degree.find("gfr.yaml:1"), std::string::npos) << degree;
  EXPECT_NE(degree.find("max_degree"), std::string::npos) << degree;
  EXPECT_NE(degree.find("8641 observations"), std::string::npos) << degree;
  EXPECT_NE(degree.find("support max_degree 91 at most"), std::string::npos) << degree;
  const std::string arc = message("max_degree: 8\narc_length_s: 1801\nfilter_order: 10\n");
  EXPECT_NE(arc.find("gfr.yaml:2"), std::string::npos) << arc;
  EXPECT_NE(arc.find("arc_length_s"), std::string::npos) << arc;
  EXPECT_NE(arc.find("not a multiple"), std::string::npos) << arc;
  EXPECT_NE(message("max_degree: 8\nsampling_s: 10\narc_length_s: 1800\nfilter_order: 10\n").find("output_step_s"),
            std::string::npos);
}

// Guards: a month of 5 s epochs sampled at both ends (the orbit stage's 30 d / 5 s + 1 epochs)
// gives 30 arcs of a day, not a 31st arc of one epoch that would cap the decorrelation filter
// at order 0; a remainder of half an arc or more stays an arc of its own.
TEST(Arcs, ClosingEpochJoinsTheLastArc) {
  EXPECT_EQ(arc_starts(30 * 17280 + 1, 17280).size(), 30u);
  EXPECT_EQ(arc_starts(4 * 17280 + 1, 17280), (std::vector<std::size_t>{0, 17280, 34560, 51840}));
  EXPECT_EQ(arc_starts(10, 4), (std::vector<std::size_t>{0, 4, 8}));
  EXPECT_EQ(arc_starts(9, 4), (std::vector<std::size_t>{0, 4}));
  EXPECT_EQ(arc_starts(3, 4), (std::vector<std::size_t>{0}));
}
