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
  std::string axis;            ///< the force axis, e.g. "z"
  double desired_force = 0.0;  ///< N, drawn as a line when non-zero (and no desired_column)
  /// the commanded force's column (a force_error_integral's NODE.FORCE.desired.<axis>), drawn as F_d
  /// instead of desired_force; empty: none
  std::string desired_column;
  std::vector<std::string> node_columns;  ///< virtual-object position columns to draw
  double loss_time = -1.0;                ///< s, marked when >= 0
  std::vector<double> event_times;        ///< s, the scenario's events, marked on both panels
  std::string frame = "world";            ///< the frame of the force and position axes: "world" or "task"
  /// The drawn columns' values, row-major in the order of plot_data_columns(); empty: gnuplot
  /// reads them from trace_csv by column name (slower: it parses the whole file once per curve).
  std::vector<double> data;
};

/// The trace columns a trace plot draws, in the order of PlotRequest::data:
/// t, f_ext.<axis>, f_sensed.<axis>, ee.<axis>, then the node columns, then desired_column if any.
std::vector<std::string> plot_data_columns(const PlotRequest& request);

/// path.png: the tool and the reference node in a plane of two task axes, over the environment's
/// outline; below, the path error (tool minus reference) against time on the axes off the metrics axis.
struct PathPlotRequest {
  std::string trace_csv;  ///< input
  std::string png;        ///< output (written atomically)
  std::string title;
  std::string horizontal, vertical;  ///< the plane's axes, e.g. "x", "z"
  std::string reference;             ///< the reference node, e.g. "target"
  bool equal_scale = false;          ///< one metre is as long on both axes (a plane off the metrics axis)
  std::string metrics_axis;          ///< the pressing axis: the path-error panel draws the plane's other axes
  /// the environment's outlines in the plane (a box's projection, a sphere's section): each a closed
  /// polygon of (horizontal, vertical) points, m
  std::vector<std::vector<std::pair<double, double>>> outlines;
  /// The drawn columns' values, row-major in the order of path_data_columns(); empty: gnuplot
  /// reads them from trace_csv by column name.
  std::vector<double> data;
};

/// The trace columns a path plot draws, in the order of PathPlotRequest::data:
/// ee.<horizontal>, ee.<vertical>, <reference>.<horizontal>, <reference>.<vertical>, t.
std::vector<std::string> path_data_columns(const PathPlotRequest& request);

/// One curve of a comparison plot: its label and (t, f_ext.<axis>) pairs, row-major.
struct ComparisonTrace {
  std::string label;
  std::vector<double> time_force;
};

/// True when gnuplot is on PATH.
bool gnuplot_available();
/// Runs a gnuplot script that writes its PNG to the variable `out` (`set output out`) into `png`
/// (atomically); removes `data_files` afterwards. False (and why in `error`) when gnuplot is
/// missing or fails.
bool plot_with_gnuplot(const std::string& script, const std::string& png, std::string& error,
                       const std::vector<std::string>& data_files = {});

/// Runs gnuplot; returns false (and says why in `error`) when it is missing or fails.
bool plot_trace(const PlotRequest& request, std::string& error);

/// Runs gnuplot for path.png; false (and why in `error`) when it is missing or fails.
bool plot_path(const PathPlotRequest& request, std::string& error);

/// Several traces' force on one plot (e.g. the damping sweep's cases): label -> trace.csv.
bool plot_force_comparison(const std::vector<std::pair<std::string, std::string>>& traces, const std::string& axis,
                           double desired_force, const std::string& title, const std::string& png, std::string& error);
/// The same from the numbers (binary data files, no CSV parsing); the same picture. A non-empty
/// `commanded` (a case's desired.<axis>, labelled by its case) is drawn as F_d instead of desired_force.
bool plot_force_comparison(const std::vector<ComparisonTrace>& traces, const std::string& axis, double desired_force,
                           const std::string& title, const std::string& png, std::string& error,
                           const ComparisonTrace& commanded = {});

}  // namespace mvdc::sim
