// exporter/result_writer.cpp — the dispatcher of a run's sinks.
#include "exporter/result_writer.hpp"

#include <algorithm>
#include <stdexcept>

#include "exporter/animation_sink.hpp"
#include "exporter/mesh_writer.hpp"
#include "exporter/meshes_sink.hpp"
#include "exporter/plots_sink.hpp"
#include "exporter/report_sink.hpp"
#include "exporter/tables_sink.hpp"
#include "exporter/vtk_sink.hpp"

namespace rf::exporter {
namespace {

bool contains(const std::vector<OutputFamily>& families, OutputFamily f) {
  return std::find(families.begin(), families.end(), f) != families.end();
}

// Whether a family draws the placed skin.
bool draws_surfaces(OutputFamily f, const WriterOptions& o) {
  switch (f) {
    case OutputFamily::vtk:
    case OutputFamily::animation:
    case OutputFamily::plots:
      return true;
    case OutputFamily::meshes:
      return !o.mesh_formats.empty();
    default:
      return false;
  }
}

}  // namespace

std::vector<OutputFamily> output_families(const WriterOptions& o) {
  std::vector<OutputFamily> f;
  if (o.contract_tables || o.tables) f.push_back(OutputFamily::tables);
  if (o.vtk) f.push_back(OutputFamily::vtk);
  if (o.animation) f.push_back(OutputFamily::animation);
  if (!o.mesh_formats.empty()) f.push_back(OutputFamily::meshes);
  if (o.report) f.push_back(OutputFamily::plots), f.push_back(OutputFamily::report);
  return f;
}

ResultWriter::ResultWriter(const solver::Model& model, const std::filesystem::path& out_dir,
                           const WriterOptions& options)
    : ResultWriter(model, out_dir, options, output_families(options)) {}

ResultWriter::ResultWriter(const solver::Model& model, const std::filesystem::path& out_dir,
                           const WriterOptions& options, const std::vector<OutputFamily>& families)
    : model_(model), options_(options), context_{model_, out_dir, options_, nullptr} {
  for (const auto& f : options_.mesh_formats) {
    const auto& known = mesh_formats();
    if (std::find(known.begin(), known.end(), f) == known.end())
      throw std::invalid_argument("unknown mesh format '" + f + "'");
  }
  ensure_directory(context_.out);
  ensure_directory(context_.out / "tables");
  bool need_surfaces = false;
  for (OutputFamily f : families) need_surfaces |= draws_surfaces(f, options_);
  if (options_.surfaces && need_surfaces) {
    surfaces_.skin = options_.skin ? options_.skin
                                   : std::make_shared<const Skin>(default_skin(model_, options_.beam_sections,
                                                                               options_.surface_segments,
                                                                               options_.rings_per_element));
    if (options_.save_skin) {
      ensure_directory(context_.out / "geometry");
      save_skin(context_.out / "geometry" / "skin.rfskin", *surfaces_.skin);
    }
    surfaces_.positions.resize(surfaces_.skin->parts.size());
    context_.surfaces = &surfaces_;
  } else if (options_.surfaces && options_.skin && options_.save_skin && contains(families, OutputFamily::tables)) {
    // Tables alone (a lean run): the CAD skin is still stored, so that `rodforge export` draws the CAD parts.
    ensure_directory(context_.out / "geometry");
    save_skin(context_.out / "geometry" / "skin.rfskin", *options_.skin);
  }
  const PlotsSink* plots = nullptr;
  for (OutputFamily f : {OutputFamily::tables, OutputFamily::vtk, OutputFamily::animation, OutputFamily::meshes,
                         OutputFamily::plots, OutputFamily::report}) {
    if (!contains(families, f)) continue;
    std::unique_ptr<Sink> sink;
    switch (f) {
      case OutputFamily::tables: sink = std::make_unique<TablesSink>(); break;
      case OutputFamily::vtk: sink = std::make_unique<VtkSink>(); break;
      case OutputFamily::animation: sink = std::make_unique<AnimationSink>(); break;
      case OutputFamily::meshes: sink = std::make_unique<MeshesSink>(); break;
      case OutputFamily::plots: {
        auto p = std::make_unique<PlotsSink>();
        plots = p.get();
        sink = std::move(p);
        break;
      }
      case OutputFamily::report: {
        const ReportLinks links{contains(families, OutputFamily::vtk) && model_.n_elements > 0,
                                contains(families, OutputFamily::animation) && surfaces_.skin != nullptr};
        sink = std::make_unique<ReportSink>(plots, links);
        break;
      }
    }
    add_sink(std::move(sink));
  }
}

ResultWriter::~ResultWriter() = default;

void ResultWriter::add_sink(std::unique_ptr<Sink> sink) {
  sink->begin(context_);
  sinks_.push_back(std::move(sink));
}

const Skin& ResultWriter::skin() const {
  static const Skin empty;
  return surfaces_.skin ? *surfaces_.skin : empty;
}

void ResultWriter::write_frame(const FrameData& f, bool last) {
  for (const auto& sink : sinks_) sink->on_step(f);
  if (!(options_.all_steps || last || f.step == 0)) return;
  compute_element_frames(model_, *f.X_WN, element_frames_);
  if (surfaces_.skin)
    for (std::size_t p = 0; p < surfaces_.skin->parts.size(); ++p)
      place_part(surfaces_.skin->parts[p], *f.X_WN, element_frames_, surfaces_.positions[p]);
  const Frame frame{f, element_frames_};
  for (const auto& sink : sinks_) sink->on_frame(frame);
}

void ResultWriter::finish(const RunSummary& run_in) {
  RunSummary run = run_in;
  if (run.model_hash.empty()) run.model_hash = file_content_hash(run.model_file);
  for (const auto& sink : sinks_) sink->finish(run);
  write_summary(context_.out / "summary.json", model_, run);
}

}  // namespace rf::exporter
