// Config reading: declared keys, defaults, checks, unknown keys and error locations.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/config.hpp"

using graceloop::InputError;
using graceloop::config::Node;

namespace {

struct Orbit {
  double span_days;
  int degree;
  std::string integrator;
};

Orbit read_orbit(const Node& n) {
  Orbit o;
  o.span_days = n.get<double>("span_days", 30.0, "d", "length of the simulation", graceloop::config::positive);
  o.degree = n.require<int>("degree", "1", "maximum degree of the field");
  o.integrator = n.get<std::string>("integrator", "adams", "", "CVODE method",
                                    graceloop::config::one_of({"adams", "bdf"}));
  n.finish();
  return o;
}

std::string error_of(const std::string& text) {
  try {
    read_orbit(Node::from_string(text, "scenario.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, DefaultsAndValues) {
  auto o = read_orbit(Node::from_string("degree: 90\n", "s.yaml"));
  EXPECT_EQ(o.degree, 90);
  EXPECT_DOUBLE_EQ(o.span_days, 30.0);
  EXPECT_EQ(o.integrator, "adams");
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  std::string e = error_of("degree: 90\nspan_dayz: 3\n");
  EXPECT_NE(e.find("scenario.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("span_dayz"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(Config, BadValueNamesValueAndExpectation) {
  std::string e = error_of("degree: 90\nspan_days: -2\n");
  EXPECT_NE(e.find("scenario.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("-2"), std::string::npos) << e;
  EXPECT_NE(e.find("must be > 0"), std::string::npos) << e;
  e = error_of("degree: ninety\n");
  EXPECT_NE(e.find("'ninety' is not a valid integer"), std::string::npos) << e;
  e = error_of("degree: 3\nintegrator: rk4\n");
  EXPECT_NE(e.find("is not one of: adams, bdf"), std::string::npos) << e;
}

// Guards issue 22: `.inf` is a YAML number; a positive (or non-negative) key refuses it at
// the key, naming file and line, instead of passing it on (a controller rate of .inf gave a
// period of 0 s; .inf as srp.flux_w_m2 ended in an internal precondition).
TEST(Config, InfinityIsNotPositive) {
  for (const char* value : {".inf", "-.inf", ".nan"}) {
    const std::string e = error_of(std::string("degree: 90\nspan_days: ") + value + "\n");
    EXPECT_NE(e.find("scenario.yaml:2"), std::string::npos) << e;
    EXPECT_NE(e.find("span_days"), std::string::npos) << e;
  }
  EXPECT_NE(error_of("degree: 90\nspan_days: .inf\n").find("is not finite: expected a finite number > 0"), std::string::npos);
  EXPECT_EQ(graceloop::config::non_negative(std::numeric_limits<double>::infinity()).value_or(""),
            "is not finite: expected a finite number >= 0");
  EXPECT_FALSE(graceloop::config::non_negative(0.0));
}

TEST(Config, MissingRequiredKey) {
  std::string e = error_of("span_days: 2\n");
  EXPECT_NE(e.find("'degree'"), std::string::npos) << e;
  EXPECT_NE(e.find("required key is missing"), std::string::npos) << e;
}

TEST(Config, SyntaxErrorHasLine) {
  std::string e = error_of("degree: 90\nspan_days: [1, 2\n");
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
  EXPECT_NE(e.find("scenario.yaml:"), std::string::npos) << e;
}

TEST(Config, DocumentationModeListsEveryKeyOnce) {
  std::vector<graceloop::config::KeyDoc> keys;
  read_orbit(Node::documentation(&keys));
  ASSERT_EQ(keys.size(), 3u);
  EXPECT_EQ(keys[0].path, "span_days");
  EXPECT_EQ(keys[0].unit, "d");
  EXPECT_FALSE(keys[0].required);
  EXPECT_TRUE(keys[1].required);
  std::string md = graceloop::config::markdown(keys);
  EXPECT_NE(md.find("| `degree` | integer |"), std::string::npos) << md;
}

TEST(Config, ResolvedConfigIncludesDefaultsAndIsStable) {
  auto a = Node::from_string("degree: 90\n", "a.yaml");
  read_orbit(a);
  auto b = Node::from_string("integrator: adams\ndegree: 90\nspan_days: 30\n", "b.yaml");
  read_orbit(b);
  EXPECT_EQ(a.resolved_yaml(), b.resolved_yaml());
  EXPECT_NE(a.resolved_yaml().find("span_days: 30"), std::string::npos) << a.resolved_yaml();
}

TEST(Config, NestedSectionsAndSequences) {
  auto n = Node::from_string("forces:\n  drag: {c_d: 2.5}\nshapes:\n  - {name: a}\n  - {name: b, x: 1}\n", "n.yaml");
  auto forces = n.child("forces", "force models");
  EXPECT_DOUBLE_EQ(forces.child("drag", "drag").get<double>("c_d", 2.25, "1", "drag coefficient"), 2.5);
  auto shapes = n.sequence("shapes", "shapes");
  ASSERT_EQ(shapes.size(), 2u);
  EXPECT_EQ(shapes[1].require<std::string>("name", "", "name"), "b");
  try {
    shapes[1].finish();
    FAIL() << "unknown key x not reported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shapes[1].x"), std::string::npos) << e.what();
  }
}

// A key that is not a plain scalar (a complex key `? [a]: 1`, a mapping or null as key) is an
// input error at its line, not an uncaught conversion exception in the unknown-key check: the
// fuzz_yaml harness found `? !: : 363e6` aborting finish().
TEST(Config, NonScalarKeysAreInputErrors) {
  for (const std::string text : {"span_days: 1\n? [a, b]\n: 3\n", "span_days: 1\n? {a: 1}\n: 2\n",
                                 "span_days: 1\n~: 4\n", "? !: : 363e6,\n"}) {
    try {
      Node::from_string(text, "k.yaml").finish();
      FAIL() << "accepted: " << text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("k.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find("plain name"), std::string::npos) << what;
    }
  }
}

// Guards the range check of issue 22's bounded keys (integrator.step_s 0.1..30 s,
// gfr.iterations 1..20, ...): inside and at the bounds accepted, outside and NaN refused with
// the range and the reason.
TEST(Config, RangesNameTheirBounds) {
  const auto step = graceloop::config::within(0.1, 60.0, "s");
  EXPECT_FALSE(step(5.0));
  EXPECT_FALSE(step(0.1));
  EXPECT_EQ(step(1e9).value_or(""), "must be within 0.1..60 (s)");
  EXPECT_TRUE(step(std::nan("")));
  EXPECT_FALSE(graceloop::config::int_within(1, 20, "why")(20));
  EXPECT_EQ(graceloop::config::int_within(1, 20, "why")(1000000).value_or(""), "must be within 1..20 (why)");
}
