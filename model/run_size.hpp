// model/run_size.hpp — what a run of a Spec will take, estimated from the Spec alone (before anything is
// allocated), and the limits a run must stay within unless the user says otherwise (`--allow-large`).
// The figures per element and per frame are measured (docs/limits.md gives the command).
#pragma once
#include <cstdint>

#include "common/diagnostics.hpp"
#include "model/spec.hpp"

namespace rf::model {

struct RunSizeEstimate {
  std::int64_t elements = 0;       // beam elements
  std::int64_t nodes = 0;          // beam nodes and rigid bodies
  std::int64_t stored_frames = 0;  // frames written: load increments (statics), output times (dynamics)
  double surface_bytes = 0.0;      // size of the surfaces' mesh files
  double memory_bytes = 0.0;       // peak resident memory of the solve with its outputs
  double output_bytes = 0.0;       // written to the output folder
};

RunSizeEstimate estimate_run_size(const Spec& spec);

/// What this machine offers the run: its memory and the output folder's free space (0: unknown, not checked).
struct RunSizeLimits {
  double memory_bytes = 0.0;  // what a run may take (the caller leaves some for the system)
  double disk_bytes = 0.0;
  std::int64_t max_frames = 10000;  // more are almost always a mistaken output_interval or duration
};

/// Errors into `sink` for every figure of `estimate` past `limits`, each saying what to change and that
/// `--allow-large` runs it anyway.
void check_run_size(const Spec& spec, const RunSizeEstimate& estimate, const RunSizeLimits& limits,
                    DiagnosticSink& sink);

/// "1.3 GB", "420 MB", "12 kB": a byte count for messages.
std::string format_bytes(double bytes);

}  // namespace rf::model
