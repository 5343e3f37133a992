// exporter/write_controllers.cpp — controllers.csv.
#include "exporter/write_controllers.hpp"

namespace rf::exporter {

ControllerTableWriter::ControllerTableWriter(const std::filesystem::path& path) : file_(path) {
  file_.stream() << "step,time,controller,input,sampled_at,target,measurement,error,command,saturated\n";
}

void ControllerTableWriter::write(int step, double time, const solver::Model& m,
                                  const std::vector<solver::ControllerMemory>& memory) {
  std::ostream& os = file_.stream();
  for (size_t i = 0; i < m.controllers.size() && i < memory.size(); ++i) {
    const solver::ControllerMemory& c = memory[i];
    os << step << ',' << time << ',' << m.controllers[i].name << ',' << m.controllers[i].command_name << ','
       << c.last_sample << ',' << c.target << ',' << c.measurement << ',' << c.error << ',' << c.command << ','
       << (c.saturated ? 1 : 0) << '\n';
  }
}

void ControllerTableWriter::close() { file_.commit(); }

}  // namespace rf::exporter
