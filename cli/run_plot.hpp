// cli/run_plot.hpp — the `plot` subcommand: one quantity from the result tables of several runs (or
// several items of one run) drawn against each other, as an SVG plot and the merged CSV table.
// For comparing design variants, e.g. the three joint variants of samples/grm/.
#pragma once
#include <string>
#include <vector>

namespace rf::cli {

struct PlotOptions {
  std::string out_svg;                // plot to write
  std::string out_csv;                // merged table (x, then one column per series); empty: none
  std::vector<std::string> series;    // LABEL=TABLE.csv (repeatable)
  std::string x = "time";             // column for the abscissa
  std::string y;                      // a column, or |a,b,c| for the norm of several columns
  std::string where;                  // COLUMN=VALUE: only the rows of one item (a point, a joint)
  std::string title, x_label, y_label;
};

int run_plot(const PlotOptions& options);

}  // namespace rf::cli
