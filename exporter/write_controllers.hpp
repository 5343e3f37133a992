// exporter/write_controllers.hpp — tables/controllers.csv: per controller and step, the signals of its last sample
// (held until the next one), streamed as the run goes.
#pragma once
#include <filesystem>
#include <vector>

#include "exporter/atomic_file.hpp"
#include "solver/model.hpp"

namespace rf::exporter {

/// Header: step,time,controller,input,sampled_at,target,measurement,error,command,saturated. target and
/// measurement are in the measured quantity's unit (rad or m), measurement as the controller saw it (through its
/// sensor's delay and quantisation), error = target - measurement, command in the input's unit (N m, N, rad, m, or
/// a load's or actuation's level), saturated 1 when the command was held at a limit. sampled_at is the time of the
/// sample the row's values come from.
class ControllerTableWriter {
 public:
  explicit ControllerTableWriter(const std::filesystem::path& path);
  void write(int step, double time, const solver::Model& model, const std::vector<solver::ControllerMemory>& memory);
  void close();

 private:
  AtomicFile file_;
};

}  // namespace rf::exporter
