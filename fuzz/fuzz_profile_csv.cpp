// fuzz/fuzz_profile_csv.cpp — libFuzzer target for the profile-table reader: the input is written as the CSV
// file a load's `profile: {type: table | spline, file: ...}` names, and a model using it is read. The first
// byte picks the profile type (a table's linear or cubic interpolation, or a spline's two end conditions).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "model/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const std::string dir = "/tmp/rodforge_fuzz_profile_" + std::to_string(::getpid());
  static const bool made = [] {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return !ec;
  }();
  if (!made) return 0;
  std::ofstream(dir + "/p.csv", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  static const char* const kProfiles[] = {"{type: table, file: p.csv}",
                                          "{type: table, file: p.csv, interpolation: cubic}",
                                          "{type: spline, file: p.csv}", "{type: spline, file: p.csv, ends: natural}"};
  const std::string model = std::string(R"(beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 2
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1, mass_per_length: 1, rotary_inertia: [1, 1, 1]}
supports:
  - {point: arm.start, type: clamp}
loads:
  - {type: force, point: arm.end, value: [0, 0, -1], profile: )") +
                            kProfiles[data[0] % 4] + R"(}
analysis: {type: dynamic, duration: 1, step: 0.1}
)";
  rf::DiagnosticSink sink;
  (void)rf::model::read_spec_from_string(model, dir + "/model.yaml", sink);
  return 0;
}
