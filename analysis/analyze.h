// `mvdc analyze`: per-axis poles, dominant damping and the delay margin of a scenario case's
// in-contact loop (docs/analysis.md).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "analysis/delay_margin.h"
#include "analysis/linearize.h"

namespace mvdc::analysis {

struct AxisReport {
  std::string axis;
  bool force_loop = false;                  ///< the delayed force feeds back on this axis
  std::vector<std::complex<double>> poles;  ///< continuous closed loop at T = 0, 1/s (by participation)
  std::complex<double> dominant{0.0, 0.0};  ///< the pole with the largest real part
  double dominant_damping_ratio = 0.0;      ///< -Re / |p|
  double least_damping_ratio = 1.0;         ///< over this axis' complex poles
  double task_inertia = 0.0;                ///< 1 / (J M^-1 J^T)_aa, kg
};

struct AnalysisReport {
  LinearizedCase lin;
  DelayMargin sampled;           ///< the 1-period sampled loop as implemented (the verdict)
  DelayMargin continuous;        ///< the ideal continuous-time loop (quasi-polynomial)
  std::vector<AxisReport> axes;  ///< without the roots at rest (continuous.roots_at_rest, the free modes)
  double configured_spectral_radius =
      0.0;  ///< sampled loop at the configured dead time; NaN: not computed (kMaxDirectCheckStates)
  bool configured_stable = false;
  /// The sampled loop's root of largest |z| at the configured dead time; its angle / (2 pi dt) is
  /// the frequency of the mode that grows when the loop is unstable, Hz.
  double configured_frequency_hz = 0.0;
  /// A sticking contact whose loop is unstable at the configured dead time: the oscillation grows
  /// until the friction slips at mu_k F_n, a stick-slip limit cycle near configured_frequency_hz.
  bool stick_slip = false;
};

/// Linearizes and analyses one case with its source held at `at` (ConfigError for a case that
/// cannot be linearized).
AnalysisReport analyze_case(const sim::ScenarioCase& scenario, const AnalysisPoint& at = {});

std::string report_text(const std::vector<AnalysisReport>& reports);
std::string report_json(const std::vector<AnalysisReport>& reports);

}  // namespace mvdc::analysis
