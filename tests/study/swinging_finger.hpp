// tests/study/swinging_finger.hpp — a project for study tests whose designs take as long as asked: the sample
// finger (its STL read from the source tree) swinging under gravity for the parameter `duration` seconds.
#pragma once
#include <filesystem>
#include <fstream>

#include "tests/test_utils/paths.hpp"

namespace rf::test {

/// Writes DIR/swing.yaml.
inline void write_swinging_finger(const std::filesystem::path& dir) {
  std::ofstream(dir / "swing.yaml") << "title: swinging finger\nparameters:\n  duration: 0.01\ngeometry:\n"
                                       "  - {file: "
                                    << source_path("samples/soft_finger/finger.stl").string()
                                    << ", unit: mm}\n"
                                       "materials:\n  silicone: {E: 0.6e6, nu: 0.49, density: 1070}\n"
                                       "parts:\n  - {select: \"*\", name: finger, role: soft, material: silicone, "
                                       "stations: 11, start_near: [0, 0, 0]}\n"
                                       "supports:\n  - {part: finger, end: start, type: clamp}\n"
                                       "loads:\n  - {type: gravity, value: [0, 0, -9.81]}\n"
                                       "analysis:\n  type: dynamic\n  duration: ${duration}\n  step: 1.0e-3\n"
                                       "  output_interval: ${duration}\n  adaptive: false\n"
                                       "outputs:\n  points: [finger.end]\n";
}

}  // namespace rf::test
