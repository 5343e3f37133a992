// solver/time_profile.hpp — time histories: the factor that scales a load in dynamics, the prescribed
// motion q_d(t) of a driven joint, or a prescribed joint force. Each gives its value, rate and
// acceleration, so that driven joints can impose consistent velocities and accelerations.
#pragma once
#include <string>
#include <vector>

namespace rf::solver {

struct ProfileValue {
  double value = 0.0, rate = 0.0, accel = 0.0;  // f(t), f'(t), f''(t)
};

struct TimeProfile {
  enum class Kind {
    Constant,    // `to` for all t (applied suddenly at t = 0)
    Ramp,        // from -> to, linear between start and end
    Smooth,      // from -> to, quintic 10s^3 - 15s^4 + 6s^5 (C2; the same as Polynomial of order 5)
    Sine,        // offset + amplitude sin(2 pi frequency t + phase)
    BangBang,    // from -> to with constant acceleration, then the opposite deceleration (triangular
                 // velocity, S-shaped value, peak |f''| = 4 |to - from| / T^2)
    Trapezoid,   // from -> to with a trapezoidal velocity: accelerate during accel_fraction of the
                 // window, cruise, decelerate during the same time
    Polynomial,  // from -> to along the smoothstep of `order` 3, 5 or 7 (C1, C2, C3)
    Spline,      // cubic spline through (knot_t, knot_value), held constant outside
    Table,       // piecewise linear through (knot_t, knot_value), held constant outside
  } kind = Kind::Constant;
  double start = 0.0, end = 0.0;    // [s] window kinds
  double from = 0.0, to = 1.0;      // window kinds; Constant uses `to`
  double frequency = 0.0;           // [Hz] Sine
  double phase = 0.0;               // [rad] Sine
  double amplitude = 1.0, offset = 0.0;  // Sine
  double accel_fraction = 1.0 / 3.0;     // Trapezoid, in (0, 0.5]
  int order = 5;                         // Polynomial
  std::vector<double> knot_t, knot_value;
  std::vector<double> knot_accel;        // Spline: second derivatives at the knots (from make_spline)

  ProfileValue evaluate(double t) const;
  double value(double t) const { return evaluate(t).value; }
  /// The value the history settles at (`to`, the last knot; `offset` for a sine): statics drives a
  /// joint to load_factor times this.
  double final_value() const;
  /// Time after which the history is constant (end of the window, last knot; 0 for constant; +inf sine).
  double settle_time() const;
};

/// Fills knot_accel of a Spline profile from its knots: `rest_ends` makes the slope zero at both ends
/// (point-to-point motion starting and ending at rest), else natural ends (zero second derivative).
/// Knot times must be strictly increasing (checked by the model reader) and there must be >= 2 knots.
void make_spline(TimeProfile& profile, bool rest_ends);

}  // namespace rf::solver
