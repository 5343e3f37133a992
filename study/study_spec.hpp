// study/study_spec.hpp — a study file read (docs/studies.md): the base project, the designs (each a set of
// parameter values) and the criteria checked on every design's results. The study stage sits above the
// pipeline: it reads result folders that `rodforge run` wrote and never touches a model itself.
#pragma once
#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostics.hpp"

namespace rf::study {

/// One design: its id (d001, ... or a table's `design` column) and a value for each of StudySpec::parameters.
struct Design {
  std::string id;
  std::vector<double> values;  // in the order of StudySpec::parameters
  SourceLoc src;               // its table row, or the `designs` key
};

/// Where a criterion's number comes from: one table of a design's results and a reduction over its rows.
struct Measure {
  enum class Item { Summary, Point, Beam, Reaction, Joint, Mode };
  Item item = Item::Summary;
  std::string name;            // the point, beam, support point or joint; the mode's number; empty for Summary
  std::optional<int> element;  // Beam: one element only
  std::string quantity;        // a column, or a derived quantity (docs/studies.md)
  std::string of;              // final, max, min, max_abs
};

/// A requirement on one number of a design's results.
struct Criterion {
  std::string name;
  std::optional<Measure> measure;  // either a measure
  std::string expression;          // or a muParser expression of earlier criteria and the parameters
  std::optional<double> min, max;
  SourceLoc src;  // the criterion's map in the study file
};

struct StudySpec {
  std::string file;  // the study file
  std::string title;
  std::string base;                                   // the base project or model file, as absolute path
  bool base_is_model = false;                         // a model file: designs set its numbers by path
  std::vector<std::string> base_parameters;           // the names of a project's `parameters:`; of a model
                                                      // file, the paths set and varied
  YAML::Node base_parameters_node;                    // a project's `parameters:`, as read (design_parameters)
  std::vector<std::pair<std::string, double>> fixed;  // `set:`, in file order
  std::vector<std::string> parameters;                // the varied parameters, in file order
  std::string designs_kind;                           // grid, table or sample
  std::vector<Design> designs;
  std::vector<Criterion> criteria;
  double timeout_seconds = 0.0;  // 0: none
};

/// Reads and checks a study file: keys and values (file:line:col), the designs generated, the parameters
/// against the base project's `parameters:` (closest name suggested), criteria names and their expressions.
/// Problems go to `sink`; the result is complete only when it has no errors.
StudySpec read_study(const std::string& path, DiagnosticSink& sink);
/// Same, from text (tests); `name` is the file name in messages, and the base is relative to its folder.
StudySpec read_study_text(const std::string& yaml, const std::string& name, DiagnosticSink& sink);

/// Every parameter of the base project for `design`: its values, `set:` and the project's own for the rest
/// (expressions of them evaluated as the project's reader does). Empty with `error` set when one fails.
/// A model file's: the paths of `set:` and the design's, with their values.
std::map<std::string, double> design_parameters(const StudySpec& s, const Design& design, std::string& error);

/// The characters of the names in criteria expressions (muParser's DefineNameChars): criteria, a project's
/// parameters and a model file's paths (joints.shoulder.stiffness).
inline constexpr const char* kExpressionNameChars = "0123456789_.abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
/// Whether `name` can be a variable of an expression: of those characters, starting with a letter or '_'.
bool is_expression_name(const std::string& name);

/// Whether a YAML file is a study file (its top level has `designs` and `base`).
bool is_study_file(const std::string& path);

}  // namespace rf::study
