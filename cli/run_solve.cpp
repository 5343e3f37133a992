// cli/run_solve.cpp — orchestration only; every stage is a library call.
#include "cli/run_solve.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "cli/bind_surfaces.hpp"
#include "cli/interrupt.hpp"
#include "cli/output_folder.hpp"
#include "cli/realtime_pacer.hpp"
#include "cli/run_size_check.hpp"
#include "common/format_number.hpp"
#include "exporter/result_writer.hpp"
#include "exporter/write_linear.hpp"
#include "exporter/write_modes.hpp"
#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"
#include "model/referenced_files.hpp"
#include "model/spec.hpp"
#include "solver/dynamic_solver.hpp"
#include "solver/initial_state.hpp"
#include "solver/modal_analysis.hpp"
#include "solver/state_space.hpp"
#include "solver/static_solver.hpp"

namespace rf::cli {
namespace {

using Clock = std::chrono::steady_clock;

void print_diagnostics(const DiagnosticSink& sink) {
  for (const auto& d : sink.diagnostics()) std::cerr << d.format() << "\n";
}

// Loads and compiles, within the run size limits (cli/run_size_check.hpp; main checks the file's size first);
// prints diagnostics. Returns false when
// the model is unusable.
bool load_model(const std::string& path, const RunSizeCheck& check, model::Spec& spec, solver::Model& model,
                model::RunSizeEstimate& size) {
  DiagnosticSink sink;
  spec = model::read_spec(path, sink);
  if (!sink.has_errors()) size = check_run_fits(spec, check, sink);  // before compile_model allocates
  if (!sink.has_errors()) model = model::compile_model(spec, sink);
  print_diagnostics(sink);
  if (sink.has_errors()) {
    std::cerr << "rodforge: " << sink.error_count() << (sink.error_count() == 1 ? " error" : " errors") << " in '"
              << path << "'\n";
    return false;
  }
  return true;
}

// "10 modes about the reference state: 1.23 Hz to 456 Hz (dense; 2 rigid)".
std::string modes_message(const solver::ModalResult& r, bool about_reference) {
  std::string text = std::to_string(r.modes.size()) + (r.modes.size() == 1 ? " mode" : " modes") + " about the " +
                     (about_reference ? "reference state" : "static equilibrium");
  int rigid = 0, unstable = 0;
  for (const solver::Mode& m : r.modes) {
    rigid += m.kind == solver::ModeKind::Rigid;
    unstable += m.kind == solver::ModeKind::Unstable;
  }
  if (!r.modes.empty()) {
    char range[96];
    std::snprintf(range, sizeof range, ": %.6g Hz to %.6g Hz", r.modes.front().frequency, r.modes.back().frequency);
    text += range;
  }
  text += std::string(" (") + (r.dense ? "dense" : "shift-invert");
  if (rigid) text += "; " + std::to_string(rigid) + " rigid";
  if (unstable) text += "; " + std::to_string(unstable) + " unstable: the equilibrium is not stable";
  return text + ")";
}

// "modal analysis failed: WHY", without the core's "modal_analysis: " prefix.
std::string modal_failure(const std::exception& e) {
  std::string why = e.what();
  const std::string prefix = "modal_analysis: ";
  if (why.compare(0, prefix.size(), prefix) == 0) why.erase(0, prefix.size());
  return "modal analysis failed: " + why;
}

// "linearization failed: WHY", without the core's "linearise: " prefix.
std::string linear_failure(const std::exception& e) {
  std::string why = e.what();
  const std::string prefix = "linearise: ";
  if (why.compare(0, prefix.size(), prefix) == 0) why.erase(0, prefix.size());
  return "linearization failed: " + why;
}

int interrupted_exit(const InterruptHandler& interrupt) {
  std::cerr << "rodforge: stopped by " << signal_name(interrupt.signal_received()) << "\n";
  return 128 + interrupt.signal_received();
}

// The dynamic branch of `solve`: frames and energies streamed as they are computed.
int run_dynamic(const SolveOptions& opt, const model::Spec& spec, const solver::Model& model,
                exporter::ResultWriter& writer, Clock::time_point t0, bool progress, const InterruptHandler& interrupt) {
  bool progress_shown = false;
  const double duration = spec.analysis.dynamics.duration;
  std::optional<RealtimePacer> pacer;
  if (opt.realtime > 0.0) pacer.emplace(opt.realtime);
  auto on_frame = [&](const solver::DynamicFrame& f) {
    exporter::FrameData fd;
    fd.step = f.step;
    fd.time = f.time;
    fd.X_WN = f.X_WN;
    fd.velocity = f.v;
    fd.acceleration = f.vdot;
    fd.elem_strain = &f.ws->elem_strain;
    fd.elem_stress = &f.ws->elem_stress;
    fd.constraint_forces = f.constraint_forces;
    fd.joint_q = f.joint_q;
    if (f.state) fd.inputs = &f.state->inputs;
    if (f.state && !f.state->controllers.empty()) fd.controllers = &f.state->controllers;
    exporter::EnergyRow e;
    e.step = f.step;
    e.time = f.time;
    e.kinetic = f.kinetic;
    e.elastic = f.elastic;
    e.gravitational = f.gravitational;
    e.external_work = f.external_work;
    e.dissipated = f.dissipated;
    e.actuation_work = f.drive_work;
    fd.energy = &e;
    writer.write_frame(fd, f.time >= duration * (1.0 - 1e-12));
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    if (progress && elapsed > 1.0) {
      if (pacer && pacer->started())
        std::fprintf(stderr, "\rrodforge: dynamic, t = %.4g of %.4g s, %.1f s, lag %.3g ms (%d of %d steps late)   ",
                     f.time, duration, elapsed, pacer->report().final_lag * 1e3, pacer->report().late_steps,
                     pacer->report().steps);
      else
        std::fprintf(stderr, "\rrodforge: dynamic, t = %.4g of %.4g s, %.1f s   ", f.time, duration, elapsed);
      progress_shown = true;
    }
  };
  // summary.json's "realtime" and the closing line on stderr, whatever way the run ends.
  auto report_pacing = [&](exporter::RunSummary& run) {
    if (!pacer) return;
    run.realtime = pacer->report().json();
    if (!opt.quiet) std::cerr << (progress_shown ? "\n" : "") << "rodforge: " << pacer->report().line() << "\n";
    progress_shown = false;
  };
  // Optionally from the static equilibrium under the loads and drives at t = 0 (e.g. sagged under gravity).
  std::vector<SE3> start_pose;
  if (spec.analysis.dynamics.initial_state == "static") {
    solver::StaticOptions initial = model::static_options(spec.analysis.statics);
    initial.stop = interrupt.stop_flag();
    const solver::StaticResult eq = solver::solve_equilibrium_at(model, 0.0, initial);
    if (!eq.converged) {
      exporter::RunSummary run;
      run.status = eq.interrupted ? "interrupted" : "failed";
      run.analysis = "dynamic";
      run.message = eq.interrupted ? "interrupted during the initial static equilibrium (initial_state: static)"
                                   : "the initial static equilibrium (initial_state: static) did not converge: " +
                                         eq.message;
      run.model_file = opt.model_path;
      run.model_hash = exporter::model_content_hash(opt.model_path, model::referenced_files(spec));
      run.X_WN = model.node_X0;
      writer.finish(run);
      std::cerr << "rodforge: " << opt.model_path << ": " << run.message << "\n";
      return eq.interrupted ? interrupted_exit(interrupt) : kSolveFailed;
    }
    start_pose = eq.X_WN;
  }
  solver::DynamicOptions options = model::dynamic_options(spec.analysis.dynamics);
  options.stop = interrupt.stop_flag();
  options.inputs = opt.inputs;
  // The caller's control, with the last state it saw, so that the results so far are kept when it throws.
  std::vector<SE3> X_last = start_pose.empty() ? model.node_X0 : start_pose;
  double t_last = 0.0;
  // Paced after the step's frame is written and before the control sees the state: a controller in the loop
  // samples when the state is due, as on the real machine.
  if (opt.control || pacer)
    options.control = [&](solver::State& s, const solver::Workspace& ws) {
      X_last = s.X_WN;
      t_last = s.time;
      if (pacer) pacer->release(s.time, interrupt.stop_flag());
      if (opt.control) opt.control(s, ws);
    };
  solver::DynamicResult r;
  try {
    r = solver::solve_dynamic(model, options, on_frame, nullptr, start_pose.empty() ? nullptr : &start_pose);
  } catch (...) {
    // The exception's own message (its first line: a Python error's traceback follows) says which input or
    // controller failed; it is rethrown unchanged.
    std::string why;
    try {
      throw;
    } catch (const std::exception& e) {
      why = e.what();
      why = why.substr(0, why.find('\n'));
    } catch (...) {
    }
    exporter::RunSummary run;
    run.status = "failed";
    run.analysis = "dynamic";
    run.message = "stopped at t = " + format_significant(t_last, 6) + " s by an exception from the control" +
                  (why.empty() ? "" : ": " + why);
    run.model_file = opt.model_path;
    run.model_hash = exporter::model_content_hash(opt.model_path, model::referenced_files(spec));
    run.load_factor = t_last;
    run.X_WN = X_last;
    report_pacing(run);
    writer.finish(run);
    throw;
  }
  if (progress_shown) {
    std::fprintf(stderr, "\n");
    progress_shown = false;
  }
  exporter::RunSummary run;
  run.status = r.completed ? "converged" : r.interrupted ? "interrupted" : "failed";
  run.analysis = "dynamic";
  run.message = r.message;
  run.model_file = opt.model_path;
  run.model_hash = exporter::model_content_hash(opt.model_path, model::referenced_files(spec));
  run.steps = r.steps;
  run.rejected_steps = r.rejected_steps;
  run.newton_iterations = r.newton_iterations;
  run.load_factor = r.time;  // dynamics: the time reached
  run.output_points = spec.outputs.points;
  for (const auto& s : spec.supports) run.support_points.push_back(s.point);
  run.X_WN = r.X_WN;
  run.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  report_pacing(run);
  writer.finish(run);
  if (!r.completed) {
    std::cerr << "rodforge: " << opt.model_path << ": " << r.message << "\n"
              << "rodforge: results up to t = " << r.time << " s are in " << opt.out_dir << "\n";
    return r.interrupted ? interrupted_exit(interrupt) : kSolveFailed;
  }
  if (!opt.quiet) std::cerr << "rodforge: " << r.message << "\n";
  std::cout << "results: " << opt.out_dir << "/summary.json"
            << (writer.options().tables ? ", " + opt.out_dir + "/tables/" : "") << "\n";
  return kOk;
}

}  // namespace

int run_validate(const std::string& path, bool allow_large) {
  model::Spec spec;
  solver::Model model;
  model::RunSizeEstimate size;
  if (!load_model(path, {allow_large, ""}, spec, model, size)) return kInputError;
  std::cout << path << ": valid (" << model.beam_name.size() << " beams, " << model.n_elements << " elements, "
            << model.body_name.size() << " rigid bodies, " << model.n_nodes << " nodes, " << spec.supports.size()
            << " supports, " << model.loads.size() << " nodal loads); a run " << describe_run_size(size) << "\n";
  return kOk;
}

void apply_output_formats(const std::vector<std::string>& formats, bool png_plots, exporter::WriterOptions& w) {
  const std::vector<std::string>& f = formats.empty() ? model::kDefaultOutputFormats : formats;
  auto has = [&](const char* name) { return std::find(f.begin(), f.end(), name) != f.end(); };
  w.contract_tables = w.step_tables = w.tables = has("csv");
  w.vtk = has("vtk");
  w.animation = has("animation") || has("glb");
  w.report = has("report") || has("png");
  w.png_plots = w.report && (has("png") || png_plots);
  w.mesh_formats.clear();
  for (const char* m : {"stl", "obj", "ply", "3mf", "gltf", "glb"})
    if (has(m)) w.mesh_formats.push_back(m);
}

int run_solve(const SolveOptions& opt) {
  const auto t0 = Clock::now();
  for (const std::string& f : opt.outputs) {
    const auto& known = model::output_formats();
    if (std::find(known.begin(), known.end(), f) != known.end()) continue;
    const std::string guess = closest_match(f, known);
    std::cerr << "rodforge: error: --outputs: unknown output format '" << f << "'"
              << (guess.empty() ? "" : " (did you mean '" + guess + "'?)") << "; formats:";
    for (size_t i = 0; i < known.size(); ++i) std::cerr << (i ? ", " : " ") << known[i];
    std::cerr << "\n";
    return kInputError;
  }
  model::Spec spec;
  solver::Model model;
  model::RunSizeEstimate size;
  if (!load_model(opt.model_path, {opt.allow_large, opt.out_dir}, spec, model, size)) return kInputError;
  if (opt.realtime > 0.0 && spec.analysis.type != "dynamic") {
    std::cerr << "rodforge: error: " << opt.model_path << ": --realtime paces a dynamic analysis; this model's "
              << "analysis is " << spec.analysis.type << "\n";
    return kInputError;
  }
  if (!opt.quiet && worth_reporting(size)) std::cerr << "rodforge: this run " << describe_run_size(size) << "\n";
  std::optional<OutputLock> lock;
  if (!opt.output_locked) {
    std::string error;
    lock = lock_output_folder(opt.out_dir, error);
    if (!lock) {
      std::cerr << "rodforge: " << error << "\n";
      return kOutputError;
    }
  }
  const InterruptHandler interrupt;

  const bool progress = !opt.quiet && ::isatty(STDERR_FILENO);
  bool progress_shown = false;
  try {
    exporter::WriterOptions wopt;
    wopt.all_steps = spec.outputs.all_steps;
    apply_output_formats(opt.outputs.empty() ? spec.outputs.formats : opt.outputs, spec.outputs.png_plots, wopt);
    wopt.points = spec.outputs.points;  // points.csv and the plots follow the model's outputs section
    wopt.dynamics = spec.analysis.type == "dynamic";
    {  // CAD surfaces of the model file, bound once and stored with the results (geometry/skin.rfskin)
      DiagnosticSink sink;
      wopt.skin = bind_surfaces(spec, model, wopt, sink);
      print_diagnostics(sink);
      if (sink.has_errors()) {
        std::cerr << "rodforge: the surfaces of '" << opt.model_path << "' cannot be read\n";
        return kInputError;
      }
    }
    // Every output family the options switch on (the run's choice of outputs plugs in here).
    // An earlier run's results never mix with this one's.
    if (lock ? lock->used_before() : opt.output_used_before) clear_previous_results(opt.out_dir);
    exporter::ResultWriter writer(model, opt.out_dir, wopt, exporter::output_families(wopt));
    if (spec.analysis.type == "dynamic") return run_dynamic(opt, spec, model, writer, t0, progress, interrupt);
    auto on_step = [&](const solver::StaticStep& s) {
      exporter::FrameData f;
      f.step = s.step;
      f.time = s.load_factor;
      f.X_WN = s.X_WN;
      f.elem_strain = &s.ws->elem_strain;
      f.elem_stress = &s.ws->elem_stress;
      f.constraint_forces = s.constraint_forces;
      f.joint_q = s.joint_q;
      writer.write_frame(f, s.load_factor >= 1.0);
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      if (progress && elapsed > 1.0) {
        std::fprintf(stderr, "\rrodforge: static, load factor %.4f, increment %d, %.1f s   ", s.load_factor, s.step,
                     elapsed);
        progress_shown = true;
      }
    };
    // A modal or linearize analysis is about the reference state (stored as the one frame, unloaded) or about the
    // static equilibrium under the model's loads, solved and stored as a static analysis's.
    const bool modal = spec.analysis.type == "modal", linear = spec.analysis.type == "linearize";
    const std::string about_what = modal ? spec.analysis.modal.about : linear ? spec.analysis.linearize.about : "";
    const bool about_reference = about_what == "reference";
    solver::State about;
    solver::StaticResult r;
    if (about_reference) {
      about = solver::make_state(model);
      const std::vector<Vec6> unstrained(model.n_elements, Vec6::Zero());
      exporter::FrameData f;
      f.X_WN = &about.X_WN;
      f.elem_strain = f.elem_stress = &unstrained;
      f.constraint_forces = &about.lambda;
      f.joint_q = &about.joint_q;
      writer.write_frame(f, true);
      r.converged = true;
      r.X_WN = about.X_WN;
      r.reactions = Eigen::VectorXd::Zero(6 * model.n_nodes);
    } else {
      solver::StaticOptions options = model::static_options(spec.analysis.statics);
      options.stop = interrupt.stop_flag();
      r = solver::solve_static(model, options, [&](const solver::StaticStep& s) {
        on_step(s);
        if (modal || linear) about = *s.state;
      });
      if ((modal || linear) && !r.converged && !r.interrupted)
        r.message = "the static equilibrium (about: static) did not converge: " + r.message;
    }
    if (progress_shown) std::fprintf(stderr, "\n");
    for (const auto& w : r.warnings) std::cerr << opt.model_path << ": warning: " << w << "\n";
    std::optional<solver::ModalResult> modes;
    bool modes_failed = false;
    if (modal && r.converged) {
      solver::ModalOptions mo;
      mo.n_modes = spec.analysis.modal.modes;
      try {
        modes = solver::modal_analysis(model, about, mo);
        r.message = modes_message(*modes, about_reference);
      } catch (const std::invalid_argument& e) {  // the state or the model does not allow modes (the message says)
        modes_failed = true;
        r.message = modal_failure(e);
      } catch (const std::runtime_error& e) {  // the eigen solver did not converge
        modes_failed = true;
        r.message = modal_failure(e);
      }
      if (modes && (wopt.tables || wopt.contract_tables)) {
        exporter::write_modes_table(std::filesystem::path(opt.out_dir) / "tables" / "modes.csv", *modes);
        exporter::write_mode_shapes_table(std::filesystem::path(opt.out_dir) / "tables" / "mode_shapes.csv", model,
                                          about.X_WN, *modes);
      }
      if (modes && wopt.vtk) exporter::write_mode_series(opt.out_dir, model, about.X_WN, *modes);
      if (modes && wopt.animation)
        exporter::write_mode_animations(opt.out_dir, model, about.X_WN, *modes, writer.skin());
    }
    // The linear model, written to linear/ whatever the output formats (it is the analysis's result).
    std::string linear_summary;
    if (linear && r.converged) {
      try {
        const std::vector<solver::LinearInput> inputs = model::linear_inputs(spec, model);
        const std::vector<solver::LinearOutput> outputs = model::linear_outputs(spec, model);
        const solver::StateSpaceModel lm = solver::linearise(model, about, inputs, outputs);
        linear_summary = exporter::write_linear_model(std::filesystem::path(opt.out_dir) / "linear", model, lm, inputs,
                                                      outputs, about_what);
        r.message =
            "linear model about the " + std::string(about_reference ? "reference state" : "static equilibrium") + ": " +
            std::to_string(lm.n_dof) + " generalised coordinates, " + std::to_string(inputs.size()) + " inputs, " +
            std::to_string(lm.Cz.rows()) + " output rows" + (lm.first_order ? "" : " (" + lm.first_order_note + ")");
      } catch (const std::invalid_argument& e) {
        modes_failed = true;
        r.message = linear_failure(e);
      }
    }
    const bool converged = r.converged && !modes_failed;

    exporter::RunSummary run;
    run.status = converged ? "converged" : r.interrupted ? "interrupted" : "failed";
    run.analysis = spec.analysis.type;
    if (modes) run.modes = &*modes;
    if (modal) run.modes_about = spec.analysis.modal.about;
    run.linear = linear_summary;
    run.message = r.message;
    run.model_file = opt.model_path;
    run.model_hash = exporter::model_content_hash(opt.model_path, model::referenced_files(spec));
    run.steps = r.steps;
    run.rejected_steps = r.rejected_steps;
    run.newton_iterations = r.newton_iterations;
    run.load_factor = r.load_factor;
    run.output_points = spec.outputs.points;
    for (const auto& s : spec.supports) run.support_points.push_back(s.point);
    run.X_WN = r.X_WN;
    run.reactions = r.reactions;
    run.warnings = r.warnings;
    run.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    // Converged increments are kept even when the solve fails.
    writer.finish(run);
    const std::string out = opt.out_dir;
    if (!converged) {
      std::cerr << "rodforge: " << opt.model_path << ": " << r.message << "\n"
                << "rodforge: results of the converged increments are in " << out << "\n";
      return r.interrupted ? interrupted_exit(interrupt) : kSolveFailed;
    }
    if (!opt.quiet) std::cerr << "rodforge: " << r.message << "\n";
    std::cout << "results: " << out << "/summary.json" << (wopt.tables ? ", " + out + "/tables/" : "")
              << (linear ? ", " + out + "/linear/" : "") << "\n";
    return kOk;
  } catch (const exporter::OutputError& e) {
    std::cerr << "rodforge: " << e.what() << "\n";
    return kOutputError;
  }
}

}  // namespace rf::cli
