// trace.png: contact force and positions over time, drawn by gnuplot from trace.csv.
#pragma once

#include <string>
#include <vector>

namespace mvdc::sim {

struct PlotRequest {
  std::string trace_csv;                  ///< input
  std::string png;                        ///< output (written atomically)
  std::string title;
  std::string axis;                       ///< the force axis, e.g. "z"
  double desired_force = 0.0;             ///< N, drawn as a line when non-zero
  std::vector<std::string> node_columns;  ///< virtual-object position columns to draw
  double loss_time = -1.0;                ///< s, marked when >= 0
};

/// True when gnuplot is on PATH.
bool gnuplot_available();
/// Runs gnuplot; returns false (and says why in `error`) when it is missing or fails.
bool plot_trace(const PlotRequest& request, std::string& error);

/// Several traces' force on one plot (e.g. the damping sweep's cases): label -> trace.csv.
bool plot_force_comparison(const std::vector<std::pair<std::string, std::string>>& traces,
                           const std::string& axis, double desired_force, const std::string& title,
                           const std::string& png, std::string& error);

}  // namespace mvdc::sim
