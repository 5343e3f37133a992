// tests/solver/time_profile_test.cpp — the time histories of loads and joint drives: end values, peak
// rates and accelerations against their closed forms, and rates and accelerations against central
// differences of the values (and of the rates).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/time_profile.hpp"

using rf::solver::TimeProfile;
using K = TimeProfile::Kind;

namespace {

TimeProfile window(K kind, double from, double to, double start, double end) {
  TimeProfile p;
  p.kind = kind;
  p.from = from, p.to = to, p.start = start, p.end = end;
  return p;
}

// Rates and accelerations match central differences away from the kinks (where they jump).
void expect_consistent_derivatives(const TimeProfile& p, double t0, double t1, const std::vector<double>& kinks) {
  const double h = 1e-6;
  for (int i = 1; i < 200; ++i) {
    const double t = t0 + (t1 - t0) * i / 200.0;
    bool near_kink = false;
    for (double k : kinks) near_kink = near_kink || std::abs(t - k) < 2 * h;
    if (near_kink) continue;
    const auto v = p.evaluate(t);
    const double scale = 1.0 + std::abs(v.rate) + std::abs(v.accel);
    EXPECT_NEAR((p.value(t + h) - p.value(t - h)) / (2 * h), v.rate, 1e-7 * scale) << "t = " << t;
    EXPECT_NEAR((p.evaluate(t + h).rate - p.evaluate(t - h).rate) / (2 * h), v.accel, 1e-6 * scale) << "t = " << t;
  }
}

}  // namespace

TEST(TimeProfile, BangBangMatchesThePapersPeakAccelerations) {
  // Grazioso et al., GRM example: 0 -> pi/6 rad in 1 s has peak acceleration 2 pi / 3 rad/s^2, 0 -> 0.75 m
  // has 3 m/s^2, 0 -> pi/3 has 4 pi / 3 rad/s^2 (peak |f''| = 4 (to - from) / T^2), peak rate 2 (to - from) / T.
  for (double to : {M_PI / 6, 0.75, M_PI / 3}) {
    const TimeProfile p = window(K::BangBang, 0.0, to, 0.0, 1.0);
    EXPECT_DOUBLE_EQ(p.evaluate(0.25).accel, 4 * to);
    EXPECT_DOUBLE_EQ(p.evaluate(0.75).accel, -4 * to);
    EXPECT_NEAR(p.evaluate(0.5).rate, 2 * to, 1e-14);
    EXPECT_NEAR(p.value(0.5), to / 2, 1e-15);
    EXPECT_EQ(p.value(1.0), to);
    EXPECT_EQ(p.value(2.0), to);
    EXPECT_EQ(p.value(0.0), 0.0);
    expect_consistent_derivatives(p, -0.2, 1.2, {0.0, 0.5, 1.0});
  }
  // The paper's S-shaped force 0 -> 100 N in 1 s: peak second derivative 400 N/s^2.
  EXPECT_DOUBLE_EQ(window(K::BangBang, 0.0, 100.0, 0.0, 1.0).evaluate(0.1).accel, 400.0);
}

TEST(TimeProfile, TrapezoidCruisesAtTheRateThatCoversTheDistance) {
  // Accelerate for f T, cruise, decelerate for f T: the cruise rate is d / (T (1 - f)).
  TimeProfile p = window(K::Trapezoid, 0.2, 1.2, 1.0, 3.0);
  p.accel_fraction = 0.25;
  EXPECT_NEAR(p.evaluate(2.0).rate, 1.0 / (2.0 * 0.75), 1e-14);
  EXPECT_NEAR(p.evaluate(1.2).accel, (1.0 / 1.5) / 0.5, 1e-12);
  EXPECT_NEAR(p.value(3.0), 1.2, 1e-15);
  EXPECT_NEAR(p.value(2.0), 0.7, 1e-14);  // symmetric about the middle
  expect_consistent_derivatives(p, 0.8, 3.2, {1.0, 1.5, 2.5, 3.0});
  // accel_fraction 0.5 is the bang-bang profile.
  p.accel_fraction = 0.5;
  const TimeProfile b = window(K::BangBang, 0.2, 1.2, 1.0, 3.0);
  for (double t : {1.1, 1.7, 2.3, 2.9}) EXPECT_NEAR(p.value(t), b.value(t), 1e-14);
}

TEST(TimeProfile, PolynomialSmoothstepsStartAndEndAtRest) {
  for (int order : {3, 5, 7}) {
    TimeProfile p = window(K::Polynomial, -1.0, 2.0, 0.5, 1.5);
    p.order = order;
    EXPECT_NEAR(p.value(1.0), 0.5, 1e-14);
    EXPECT_NEAR(p.evaluate(0.5 + 1e-9).rate, 0.0, 1e-7);
    EXPECT_NEAR(p.evaluate(1.5 - 1e-9).rate, 0.0, 1e-7);
    if (order >= 5) EXPECT_NEAR(p.evaluate(0.5 + 1e-9).accel, 0.0, 1e-6);
    // Peak rate at the middle: 3/2, 15/8, 35/16 times the mean rate.
    const double peak = order == 3 ? 1.5 : order == 5 ? 15.0 / 8.0 : 35.0 / 16.0;
    EXPECT_NEAR(p.evaluate(1.0).rate, peak * 3.0, 1e-12);
    expect_consistent_derivatives(p, 0.3, 1.7, {0.5, 1.5});
  }
  const TimeProfile smooth = window(K::Smooth, -1.0, 2.0, 0.5, 1.5);
  TimeProfile quintic = window(K::Polynomial, -1.0, 2.0, 0.5, 1.5);
  for (double t : {0.7, 1.1, 1.4}) EXPECT_EQ(smooth.value(t), quintic.value(t));
}

TEST(TimeProfile, SplineInterpolatesItsKnotsWithContinuousAcceleration) {
  TimeProfile p;
  p.kind = K::Spline;
  p.knot_t = {0.0, 0.4, 1.0, 1.5, 2.5};
  p.knot_value = {0.0, 0.3, -0.2, 0.5, 1.0};
  for (bool rest : {true, false}) {
    rf::solver::make_spline(p, rest);
    for (size_t k = 0; k < p.knot_t.size(); ++k) EXPECT_NEAR(p.value(p.knot_t[k]), p.knot_value[k], 1e-14);
    // C2 at the inner knots.
    for (size_t k = 1; k + 1 < p.knot_t.size(); ++k) {
      const double t = p.knot_t[k], e = 1e-9;
      EXPECT_NEAR(p.evaluate(t - e).rate, p.evaluate(t + e).rate, 1e-7);
      EXPECT_NEAR(p.evaluate(t - e).accel, p.evaluate(t + e).accel, 1e-6);
    }
    if (rest) {
      EXPECT_NEAR(p.evaluate(1e-12).rate, 0.0, 1e-9);
      EXPECT_NEAR(p.evaluate(2.5 - 1e-12).rate, 0.0, 1e-9);
    } else {
      EXPECT_NEAR(p.evaluate(1e-12).accel, 0.0, 1e-9);
      EXPECT_NEAR(p.evaluate(2.5 - 1e-12).accel, 0.0, 1e-9);
    }
    expect_consistent_derivatives(p, 0.0, 2.5, p.knot_t);
  }
  // The natural spline reproduces a straight line exactly.
  TimeProfile line;
  line.kind = K::Spline;
  line.knot_t = {0.0, 0.3, 1.0, 2.0};
  line.knot_value = {1.0, 1.6, 3.0, 5.0};
  rf::solver::make_spline(line, false);
  for (double t : {0.1, 0.5, 1.7}) EXPECT_NEAR(line.value(t), 1.0 + 2.0 * t, 1e-14);
}

TEST(TimeProfile, TableInterpolatesLinearlyAndHoldsItsEnds) {
  TimeProfile p;
  p.kind = K::Table;
  p.knot_t = {0.0, 1.0, 3.0};
  p.knot_value = {0.0, 2.0, 1.0};
  EXPECT_DOUBLE_EQ(p.value(0.5), 1.0);
  EXPECT_DOUBLE_EQ(p.value(2.0), 1.5);
  EXPECT_DOUBLE_EQ(p.evaluate(2.0).rate, -0.5);
  EXPECT_DOUBLE_EQ(p.value(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(p.value(4.0), 1.0);
  EXPECT_EQ(p.final_value(), 1.0);
  EXPECT_EQ(p.settle_time(), 3.0);
}

TEST(TimeProfile, SineAndConstant) {
  TimeProfile s;
  s.kind = K::Sine;
  s.frequency = 2.0, s.phase = 0.3, s.amplitude = 0.5, s.offset = 1.0;
  EXPECT_NEAR(s.value(0.1), 1.0 + 0.5 * std::sin(4 * M_PI * 0.1 + 0.3), 1e-15);
  expect_consistent_derivatives(s, 0.0, 1.0, {});
  TimeProfile c;
  c.to = 3.0;
  EXPECT_EQ(c.value(12.0), 3.0);
  EXPECT_EQ(c.evaluate(1.0).rate, 0.0);
}
