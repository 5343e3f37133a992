// solver/controllers.cpp — the PID and state-feedback laws, the sensor's delay and quantisation, and the zero-order
// hold of the model's controllers (see controllers.hpp).
#include "solver/controllers.hpp"

#include <algorithm>
#include <cmath>

#include "common/format_number.hpp"
#include "solver/input_names.hpp"
#include "solver/lie/se3.hpp"
#include "solver/lie/so3.hpp"
#include "solver/model.hpp"
#include "solver/state.hpp"

namespace rf::solver {
namespace {

// Instants closer than this fraction of the sample period count as the same (steps end on them up to round-off).
constexpr double kSampleTolerance = 1e-9;

int ring(const ControllerMemory& m, int k) { return (m.history_head + k) % static_cast<int>(m.history_t.size()); }

// Appends (t, y[0 .. history_width)) to the sensor's history.
void record(ControllerMemory& m, double t, const double* y) {
  const int w = m.history_width;
  if (m.history_size > 0 && m.history_t[ring(m, m.history_size - 1)] >= t) {  // the same instant again
    std::copy(y, y + w, m.history_y.begin() + static_cast<long>(w) * ring(m, m.history_size - 1));
    return;
  }
  if (m.history_size == static_cast<int>(m.history_t.size())) {  // full: unroll into twice the room
    const int cap = std::max(16, 2 * m.history_size);
    std::vector<double> t2(cap), y2(static_cast<size_t>(cap) * w);
    for (int k = 0; k < m.history_size; ++k) {
      t2[k] = m.history_t[ring(m, k)];
      std::copy_n(m.history_y.begin() + static_cast<long>(w) * ring(m, k), w, y2.begin() + static_cast<long>(w) * k);
    }
    m.history_t.swap(t2);
    m.history_y.swap(y2);
    m.history_head = 0;
  }
  m.history_t[ring(m, m.history_size)] = t;
  std::copy(y, y + w, m.history_y.begin() + static_cast<long>(w) * ring(m, m.history_size));
  ++m.history_size;
}

// Drops what no query at tq or later needs (queries only move forward).
void forget_before(ControllerMemory& m, double tq) {
  while (m.history_size >= 2 && m.history_t[ring(m, 1)] <= tq) {
    m.history_head = ring(m, 1);
    --m.history_size;
  }
}

// The recorded values at time tq into out[0 .. history_width) (linear between step ends; the oldest values before
// them), after forget_before(m, tq).
void delayed(ControllerMemory& m, double tq, double* out) {
  forget_before(m, tq);
  const int w = m.history_width;
  const double* y0 = m.history_y.data() + static_cast<long>(w) * ring(m, 0);
  const double t0 = m.history_t[ring(m, 0)];
  if (m.history_size < 2 || tq <= t0) {
    std::copy(y0, y0 + w, out);
    return;
  }
  const double* y1 = m.history_y.data() + static_cast<long>(w) * ring(m, 1);
  const double s = (tq - t0) / (m.history_t[ring(m, 1)] - t0);
  for (int k = 0; k < w; ++k) out[k] = y0[k] + (y1[k] - y0[k]) * s;
}

// A state feedback's vectors, sized once.
void size_state_feedback(const Controller& c, ControllerMemory& m) {
  const Eigen::Index n_free = static_cast<Eigen::Index>(c.free_dof.size()), n_x = 2 * c.N_pinv.rows();
  m.dh = m.twist = Eigen::VectorXd::Zero(n_free);
  m.state = m.raw_state = Eigen::VectorXd::Zero(n_x);
  m.commands = m.unsaturated = Eigen::VectorXd::Zero(c.gain.rows());
  m.history_width = static_cast<int>(n_x);
}

double quantized(double y, double resolution) { return resolution > 0.0 ? resolution * std::round(y / resolution) : y; }

// x = [N^+ dh; N^+ v] into x, with dh and v the scratch of the free dofs (no allocation).
void measure_state(const Controller& c, const State& state, Eigen::VectorXd& dh, Eigen::VectorXd& v,
                   Eigen::VectorXd& x) {
  const Eigen::Index n_free = static_cast<Eigen::Index>(c.free_dof.size()), n = c.N_pinv.rows();
  int last_node = -1;
  Vec6 d = Vec6::Zero();
  for (Eigen::Index i = 0; i < n_free; ++i) {
    const int node = c.free_dof[i] / 6, k = c.free_dof[i] % 6;
    if (node != last_node) d = lie::log_se3(c.about_X_WN[node].inverse() * state.X_WN[node]), last_node = node;
    dh[i] = d[k];
    v[i] = state.v[node][k];
  }
  x.head(n).noalias() = c.N_pinv * dh;
  x.tail(n).noalias() = c.N_pinv * v;
}

std::string at_time(double t) { return "at t = " + format_significant(t, 9) + " s"; }

}  // namespace

std::vector<ControllerMemory> make_controller_memory(const Model& model) {
  std::vector<ControllerMemory> memory(model.controllers.size());
  for (size_t i = 0; i < memory.size(); ++i)
    if (model.controllers[i].law == Controller::Law::StateFeedback)
      size_state_feedback(model.controllers[i], memory[i]);
  return memory;
}

double controller_measurement(const Model& model, const Controller& c, const State& state) {
  if (c.measure == Controller::Measure::JointCoordinate) return state.joint_q[c.joint];
  const NamedPoint& p = model.points[c.point];
  const SE3 X = point_pose(model, state.X_WN, p);
  if (c.measure == Controller::Measure::PointPosition) return X.p[c.component];
  const Mat3 R0 = (model.node_X0[p.node] * p.X_NP).R;
  return lie::log_so3(X.R * R0.transpose())[c.component];
}

Eigen::VectorXd feedback_state(const Controller& c, const State& state) {
  Eigen::VectorXd dh(c.free_dof.size()), v(c.free_dof.size()), x(2 * c.N_pinv.rows());
  measure_state(c, state, dh, v, x);
  return x;
}

namespace {

// Records a state feedback's x for its sensor's delay (at every update) and, when it is due, samples it:
// x through the sensor, u = offset - K x, each command saturated. Allocates nothing once the delay's history is full.
void update_state_feedback(const Model& model, const Controller& c, ControllerMemory& m, State& state) {
  const double t = state.time;
  const bool due = c.sample_period <= 0.0 || t >= m.next_sample - kSampleTolerance * c.sample_period;
  if (!due && c.delay <= 0.0) return;
  if (m.raw_state.size() != 2 * c.N_pinv.rows()) size_state_feedback(c, m);  // memory not from make_controller_memory
  measure_state(c, state, m.dh, m.twist, m.raw_state);
  if (!m.raw_state.allFinite())
    throw ControllerError("controller '" + c.name + "': the state is not finite " + at_time(t));
  if (c.delay > 0.0) {
    record(m, t, m.raw_state.data());
    if (!due) {
      forget_before(m, t - c.delay);
      return;
    }
    delayed(m, t - c.delay, m.state.data());
  } else {
    m.state = m.raw_state;
  }
  for (Eigen::Index k = 0; k < c.state_quantization.size(); ++k)
    m.state[k] = quantized(m.state[k], c.state_quantization[k]);
  m.unsaturated.noalias() = c.gain * m.state;
  m.unsaturated = c.offsets - m.unsaturated;
  m.commands = m.unsaturated.cwiseMax(c.min).cwiseMin(c.max);
  for (Eigen::Index k = 0; k < m.commands.size(); ++k) {
    if (!std::isfinite(m.commands[k]))
      throw ControllerError("controller '" + c.name + "': its command to '" + c.command_names[k] + "' is not finite " +
                            at_time(t));
    set_input_value(model, state.inputs, c.commands[k], m.commands[k]);
  }
  m.last_sample = t;
  m.target = 0.0;
  m.measurement = m.state.size() > 0 ? m.state[0] : 0.0;
  m.error = -m.measurement;
  m.command = m.commands.size() > 0 ? m.commands[0] : 0.0;
  m.saturated = m.commands != m.unsaturated;
  if (c.sample_period > 0.0)
    m.next_sample = (std::floor(t / c.sample_period + kSampleTolerance) + 1.0) * c.sample_period;
}

}  // namespace

double next_sampling_time(const Model& model, const State& state) {
  double next = INFINITY;
  for (size_t i = 0; i < model.controllers.size(); ++i) {
    const double Ts = model.controllers[i].sample_period;
    if (Ts <= 0.0 || i >= state.controllers.size()) continue;
    const double t = state.controllers[i].next_sample;
    if (t > state.time + kSampleTolerance * Ts) next = std::min(next, t);
  }
  return next;
}

void update_controllers(const Model& model, State& state) {
  const double t = state.time;
  for (size_t i = 0; i < model.controllers.size(); ++i) {
    const Controller& c = model.controllers[i];
    ControllerMemory& m = state.controllers[i];
    if (c.law == Controller::Law::StateFeedback) {
      update_state_feedback(model, c, m, state);
      continue;
    }
    const double raw = controller_measurement(model, c, state);
    if (!std::isfinite(raw))
      throw ControllerError("controller '" + c.name + "': the measurement is not finite " + at_time(t));
    if (c.delay > 0.0) record(m, t, &raw);
    const bool due = c.sample_period <= 0.0 || t >= m.next_sample - kSampleTolerance * c.sample_period;
    if (!due) {
      if (c.delay > 0.0) forget_before(m, t - c.delay);
      continue;
    }

    double y = raw;
    if (c.delay > 0.0) delayed(m, t - c.delay, &y);
    y = quantized(y, c.quantization);
    const double r = c.target.value(t);
    const double e = r - y;
    const bool first = std::isnan(m.last_sample);
    const double dt = first ? 0.0 : t - m.last_sample;
    const double signal = c.derivative_on_measurement ? -y : e;

    // D: backward Euler of T_f D' + D = kd s' (the plain difference quotient without a filter).
    if (first || c.kd == 0.0)
      m.derivative = 0.0;
    else if (c.derivative_filter > 0.0 || dt > 0.0)
      m.derivative =
          (c.derivative_filter * m.derivative + c.kd * (signal - m.last_signal)) / (c.derivative_filter + dt);

    // I: backward rectangle, kept from winding up while the command is saturated.
    double integral = m.integral + c.ki * e * dt;
    double unsaturated = c.offset + c.kp * e + integral + m.derivative;
    double u = std::clamp(unsaturated, c.min, c.max);
    switch (c.anti_windup) {
      case Controller::AntiWindup::Clamp:
        // Conditional integration: no integration that would push further into the limit it is at.
        if (u != unsaturated && (unsaturated - u) * c.ki * e > 0.0) {
          integral = m.integral;
          unsaturated = c.offset + c.kp * e + integral + m.derivative;
          u = std::clamp(unsaturated, c.min, c.max);
        }
        break;
      case Controller::AntiWindup::BackCalculation:
        if (c.tracking_time > 0.0) integral += (u - unsaturated) * dt / c.tracking_time;
        break;
      case Controller::AntiWindup::None:
        break;
    }
    if (!std::isfinite(u))
      throw ControllerError("controller '" + c.name + "': its command to '" + c.command_name + "' is not finite " +
                            at_time(t) + " (target " + format_significant(r, 6) + ", measurement " +
                            format_significant(y, 6) + ")");
    set_input_value(model, state.inputs, c.command, u);

    m.integral = integral;
    m.last_signal = signal;
    m.last_sample = t;
    m.target = r;
    m.measurement = y;
    m.error = e;
    m.command = u;
    m.saturated = u != unsaturated;
    if (c.sample_period > 0.0)
      m.next_sample = (std::floor(t / c.sample_period + kSampleTolerance) + 1.0) * c.sample_period;
  }
}

}  // namespace rf::solver
