#include "runner/metric_schema.h"

#include <array>
#include <stdexcept>

#include "framework/log_schema.h"

namespace mvdc::sim::metric_schema {

namespace {

constexpr std::array<Metric, kSummaryCount> kSummary = {{
    {"desired_force", "N", "F_d, the desired force the metrics judge against"},
    {"peak_force", "N", "max f in the judged window"},
    {"overshoot_percent", "%",
     "100 · (max f after f first reaches F_d − F_d) / F_d, ≥ 0; 0 when f converges from "
     "below (never reaches F_d but enters the settle band)"},
    {"settling_time", "s",
     "from the integral switching on until f stays within ±`settle_band`·F_d to the end of "
     "the window (null if it never settles)"},
    {"steady_state_error", "N", "mean(f − F_d) over the last 0.3 s of the window"},
    {"ripple", "N",
     "peak-to-peak of f from first reaching F_d to the end of the window; when f converges from "
     "below, from its first entry into ±`settle_band`·F_d instead"},
    {"late_ripple", "N", "peak-to-peak of f over the last 0.5 s of the window (sustained oscillation)"},
    {"peak_impact_force", "N", "max f within 0.1 s after the first contact"},
    {"contact_time", "s", "the first contact"},
    {"integral_on_time", "s", "the integral's first switch-on"},
    {"loss_excursion_toward", "m",
     "after the loss (a scheduled removal, or the fall found after `loss_after`), the largest tool "
     "displacement toward the environment within 0.5 s"},
    {"loss_excursion_away", "m",
     "after the loss (a scheduled removal, or the fall found after `loss_after`), the largest tool "
     "displacement away from the environment within 0.5 s"},
    {"loss_displacement_50ms", "m", "the tool's displacement 50 ms after the loss (+ = away from the environment)"},
    {"finite", "0/1", "1 when every force and position stayed finite"},
    {"contact_losses", "",
     "how many times contact was lost: the true force along the pressing direction fell from "
     "> 0 to 0, over the whole run (a bounce at impact and a scheduled removal both count)"},
    {"tracking_error_max", "m",
     "the largest distance from the tool point to the reference on that node's axes (in the task frame, "
     "where the reference is written), over the whole run; each step compares the tool with the reference at "
     "the same instant (before the step advances it)"},
    {"tracking_error_rms", "m",
     "the root-mean-square distance from the tool point to the reference on that node's axes (in the task "
     "frame, where the reference is written), over the whole run; each step compares the tool with the "
     "reference at the same instant (before the step advances it)"},
    {"force_rms_error_motion", "N",
     "the root-mean-square of \\|f − F_d\\| over the steps where the reference moves and the tool is in "
     "contact (null: no such step). F_d is the force commanded at that step when the graph has a "
     "`force_error_integral` on the metrics axis (its `desired.<axis>` column: a `desired_force_schedule`, a "
     "`set:` ramp), else `metrics.desired_force`"},
    {"force_max_error_motion", "N",
     "the largest \\|f − F_d\\| over the steps where the reference moves and the tool is in contact (null: "
     "no such step). F_d is the force commanded at that step when the graph has a `force_error_integral` on "
     "the metrics axis (its `desired.<axis>` column: a `desired_force_schedule`, a `set:` ramp), else "
     "`metrics.desired_force`"},
    {"path_error_rms", "m",
     "the root-mean-square tangential path error over the steps where the reference moves: "
     "the distance from the tool to the reference on the reference's axes except the metrics axis (null: it "
     "never moves, or it has no other axis)"},
    {"friction_force_mean", "N",
     "the mean magnitude of the true friction force (the contact force's part "
     "tangential to the surfaces, `f_friction.*` in the trace) over the steps where the reference moves and the "
     "tool is in contact; 0 on frictionless objects (null: no such step)"},
    {"orientation_tracking_error_max", "deg",
     "the largest angle between the tool orientation and the orientation of that node (a trajectory whose "
     "waypoints give orientations), over the whole run, at the same instants as `tracking_error_max` (null: "
     "the node does not turn the tool)"},
}};

constexpr std::array<Metric, 7> kAnalysis = {{
    {"delay_margin_s", "s",
     "the sampled loop's delay margin (`inf` when delay-independent, 0 when unstable "
     "without delay)"},
    {"continuous_delay_margin_s", "s", "the continuous-time model's margin"},
    {"configured_spectral_radius", "",
     "the sampled loop's spectral radius at the configured dead time (< 1: "
     "stable)"},
    {"configured_dead_time_stable", "0/1", "1 when the configured dead time is inside the margin, else 0"},
    {"dominant_damping_ratio", "", "of the metrics axis (else the first force-loop axis) at T = 0"},
    {"least_damping_ratio", "", "of the metrics axis (else the first force-loop axis) at T = 0"},
    {"stick_slip_frequency_hz", "Hz", "the predicted stick–slip limit cycle's frequency; 0 when none is predicted"},
}};

}  // namespace

std::span<const Metric> summary_metrics() { return kSummary; }
std::span<const Metric> analysis_metrics() { return kAnalysis; }

std::string metrics_markdown() {
  std::string out = "| metric | unit | definition |\n|---|---|---|\n";
  for (std::size_t i = 0; i < kSummary.size(); ++i)
    out += "| `" + std::string(kSummary[i].name) + "` | " + std::string(kSummary[i].unit) + " | " +
           std::string(kSummary[i].description) + " |\n";
  return out;
}

std::string with_generated_metrics_table(std::string_view page) {
  return log_schema::with_generated_block(std::string(page), "<!-- generated: summary metrics -->\n",
                                          metrics_markdown());
}

}  // namespace mvdc::sim::metric_schema
