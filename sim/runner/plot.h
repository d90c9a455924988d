// trace.png: contact force and positions over time; path.png: the tool and its moving reference
// in the task plane. Drawn by gnuplot from the trace's numbers (only the columns drawn, as binary
// doubles) or from trace.csv.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mvdc::sim {

struct PlotRequest {
  std::string trace_csv;  ///< input
  std::string png;        ///< output (written atomically)
  std::string title;
  std::string axis;                       ///< the force axis, e.g. "z"
  double desired_force = 0.0;             ///< N, drawn as a line when non-zero
  std::vector<std::string> node_columns;  ///< virtual-object position columns to draw
  double loss_time = -1.0;                ///< s, marked when >= 0
  /// The drawn columns' values, row-major in the order of plot_data_columns(); empty: gnuplot
  /// reads them from trace_csv by column name (slower: it parses the whole file once per curve).
  std::vector<double> data;
};

/// The trace columns a trace plot draws, in the order of PlotRequest::data:
/// t, f_ext.<axis>, f_sensed.<axis>, ee.<axis>, then the node columns.
std::vector<std::string> plot_data_columns(const PlotRequest& request);

/// path.png: the tool and the reference node in a plane of two task axes.
struct PathPlotRequest {
  std::string trace_csv;  ///< input
  std::string png;        ///< output (written atomically)
  std::string title;
  std::string horizontal, vertical;  ///< the plane's axes, e.g. "x", "z"
  std::string reference;             ///< the reference node, e.g. "target"
  bool equal_scale = false;          ///< one metre is as long on both axes (a plane off the metrics axis)
  /// The drawn columns' values, row-major in the order of path_data_columns(); empty: gnuplot
  /// reads them from trace_csv by column name.
  std::vector<double> data;
};

/// The trace columns a path plot draws, in the order of PathPlotRequest::data:
/// ee.<horizontal>, ee.<vertical>, <reference>.<horizontal>, <reference>.<vertical>.
std::vector<std::string> path_data_columns(const PathPlotRequest& request);

/// One curve of a comparison plot: its label and (t, f_ext.<axis>) pairs, row-major.
struct ComparisonTrace {
  std::string label;
  std::vector<double> time_force;
};

/// True when gnuplot is on PATH.
bool gnuplot_available();
/// Runs gnuplot; returns false (and says why in `error`) when it is missing or fails.
bool plot_trace(const PlotRequest& request, std::string& error);

/// Runs gnuplot for path.png; false (and why in `error`) when it is missing or fails.
bool plot_path(const PathPlotRequest& request, std::string& error);

/// Several traces' force on one plot (e.g. the damping sweep's cases): label -> trace.csv.
bool plot_force_comparison(const std::vector<std::pair<std::string, std::string>>& traces, const std::string& axis,
                           double desired_force, const std::string& title, const std::string& png, std::string& error);
/// The same from the numbers (binary data files, no CSV parsing); the same picture.
bool plot_force_comparison(const std::vector<ComparisonTrace>& traces, const std::string& axis, double desired_force,
                           const std::string& title, const std::string& png, std::string& error);

}  // namespace mvdc::sim
