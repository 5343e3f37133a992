// exporter/read_modes.cpp — tables/modes.csv and tables/mode_shapes.csv back into solver::Mode (read_modes.hpp).
#include "exporter/read_modes.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "common/csv_row.hpp"

namespace rf::exporter {

namespace {

// One table: its header's column indices, then row by row, with file:line in every error.
class Table {
 public:
  explicit Table(const std::filesystem::path& path) : path_(path), in_(path) {
    if (!in_) throw std::runtime_error("cannot read '" + path.string() + "'");
    std::string header;
    if (!std::getline(in_, header)) fail("empty, without its header");
    const std::vector<std::string> names = split_csv_row(header);
    for (size_t i = 0; i < names.size(); ++i) column_[names[i]] = static_cast<int>(i);
  }
  int column(const std::string& name) const {
    const auto it = column_.find(name);
    if (it == column_.end()) throw std::runtime_error(path_.string() + ":1: no column '" + name + "'");
    return it->second;
  }
  bool next() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_;
      if (line.empty() || line == "\r") continue;
      row_ = split_csv_row(line);
      if (row_.size() < column_.size())
        fail("has " + std::to_string(row_.size()) + " fields, the header " + std::to_string(column_.size()));
      return true;
    }
    return false;
  }
  const std::string& text(int c) const { return row_[c]; }
  double number(int c) const {
    size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(row_[c], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != row_[c].size()) fail("'" + row_[c] + "' is not a number");
    return v;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(path_.string() + ":" + std::to_string(line_) + ": " + why);
  }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  std::map<std::string, int> column_;
  std::vector<std::string> row_;
  int line_ = 1;
};

solver::ModeKind kind_named(const std::string& name, const Table& t) {
  for (solver::ModeKind k : {solver::ModeKind::Regular, solver::ModeKind::Rigid, solver::ModeKind::Unstable})
    if (name == solver::mode_kind_name(k)) return k;
  t.fail("unknown mode kind '" + name + "'");
}

}  // namespace

std::vector<solver::Mode> read_modes(const std::filesystem::path& tables, const solver::Model& model,
                                     const std::vector<SE3>& X_WN) {
  std::vector<solver::Mode> modes;
  {
    Table t(tables / "modes.csv");
    const int c_mode = t.column("mode"), c_kind = t.column("kind");
    const char* scalars[] = {"frequency",
                             "angular_frequency",
                             "growth_rate",
                             "eigenvalue",
                             "damping_ratio",
                             "damped_frequency",
                             "damped_angular_frequency",
                             "natural_angular_frequency",
                             "overdamped",
                             "modal_mass",
                             "modal_inertia"};
    int c[11];
    for (int k = 0; k < 11; ++k) c[k] = t.column(scalars[k]);
    const char* axes[] = {"x", "y", "z", "rx", "ry", "rz"};
    int c_part[6], c_eff[6];
    for (int k = 0; k < 6; ++k) {
      c_part[k] = t.column(std::string("participation_") + axes[k]);
      c_eff[k] = t.column(std::string("effective_mass_") + axes[k]);
    }
    while (t.next()) {
      if (t.number(c_mode) != static_cast<double>(modes.size() + 1))
        t.fail("mode " + t.text(c_mode) + " where mode " + std::to_string(modes.size() + 1) + " was expected");
      solver::Mode m;
      m.kind = kind_named(t.text(c_kind), t);
      m.frequency = t.number(c[0]);
      m.angular_frequency = t.number(c[1]);
      m.growth_rate = t.number(c[2]);
      m.eigenvalue = t.number(c[3]);
      m.damping_ratio = t.number(c[4]);
      m.damped_frequency = t.number(c[5]);
      m.damped_angular_frequency = t.number(c[6]);
      m.natural_angular_frequency = t.number(c[7]);
      m.overdamped = t.number(c[8]) != 0.0;
      m.modal_mass = t.number(c[9]);
      m.modal_inertia = t.number(c[10]);
      for (int k = 0; k < 6; ++k) {
        m.participation[k] = t.number(c_part[k]);
        m.effective_mass[k] = t.number(c_eff[k]);
      }
      const double wn = m.natural_angular_frequency, z = m.damping_ratio;
      if (m.overdamped) {
        const double r = wn * std::sqrt(std::max(0.0, z * z - 1.0));
        m.roots = {std::complex<double>(-z * wn - r, 0.0), std::complex<double>(-z * wn + r, 0.0)};  // ascending
      } else if (z != 0.0 || m.damped_angular_frequency != 0.0) {
        m.roots = {std::complex<double>(-z * wn, m.damped_angular_frequency),
                   std::complex<double>(-z * wn, -m.damped_angular_frequency)};
      }
      m.shape.assign(model.n_nodes, Vec6::Zero());
      modes.push_back(std::move(m));
    }
  }
  std::map<std::string, int> node_index;
  for (int n = 0; n < model.n_nodes; ++n) node_index.emplace(model.node_name[n], n);
  std::vector<std::vector<bool>> seen(modes.size(), std::vector<bool>(model.n_nodes, false));
  Table t(tables / "mode_shapes.csv");
  const int c_mode = t.column("mode"), c_node = t.column("node");
  const char* parts[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  int c[6];
  for (int k = 0; k < 6; ++k) c[k] = t.column(parts[k]);
  while (t.next()) {
    const double number = t.number(c_mode);
    if (!(number >= 1 && number <= static_cast<double>(modes.size()) && number == std::floor(number)))
      t.fail("mode " + t.text(c_mode) + " is not in modes.csv (" + std::to_string(modes.size()) + " modes)");
    const auto it = node_index.find(t.text(c_node));
    if (it == node_index.end()) t.fail("node '" + t.text(c_node) + "' is not in the model");
    const int i = static_cast<int>(number) - 1, n = it->second;
    Vec6 u;
    for (int k = 0; k < 6; ++k) u[k] = t.number(c[k]);
    // write_mode_shapes_table wrote R dU and R dW: back into the node's body frame.
    const Mat3& R = X_WN[n].R;
    modes[i].shape[n] << R.transpose() * u.head<3>(), R.transpose() * u.tail<3>();
    seen[i][n] = true;
  }
  for (size_t i = 0; i < modes.size(); ++i)
    for (int n = 0; n < model.n_nodes; ++n)
      if (!seen[i][n])
        throw std::runtime_error((tables / "mode_shapes.csv").string() + ": mode " + std::to_string(i + 1) +
                                 " has no row for node '" + model.node_name[n] + "'");
  return modes;
}

}  // namespace rf::exporter
