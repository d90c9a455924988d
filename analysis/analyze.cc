#include "analysis/analyze.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace mvdc::analysis {

namespace {

using cd = std::complex<double>;

std::string json_number(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string("null"); }

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string margin_text(const DelayMargin& m) {
  switch (m.kind) {
    case DelayMargin::Kind::kFinite:
      return fmt::format("{:.2f} ms (crossing at {:.2f} Hz)", m.margin * 1e3, m.frequency / (2.0 * M_PI));
    case DelayMargin::Kind::kDelayIndependent: return "none: stable for every dead time";
    case DelayMargin::Kind::kUnstableWithoutDelay: return "0: unstable without any delay";
  }
  return "?";
}

std::string margin_json(const DelayMargin& m) {
  return fmt::format("{{\"kind\": {}, \"delay_margin_s\": {}, \"crossing_frequency_hz\": {}}}",
                     json_string(kind_name(m.kind)),
                     m.kind == DelayMargin::Kind::kDelayIndependent ? std::string("null") : json_number(m.margin),
                     json_number(m.frequency / (2.0 * M_PI)));
}

std::string free_modes_note(int count) {
  return fmt::format(
      "{} free mode{} (root{} at s = 0, where no dead time moves {}): motion that no stiffness holds, e.g. a "
      "7-joint arm's null-space self-motion without posture_stiffness; it drifts under a disturbance instead of "
      "oscillating, and the margin and the verdict are those of the rest of the loop",
      count, count == 1 ? "" : "s", count == 1 ? "" : "s", count == 1 ? "it" : "them");
}

}  // namespace

AnalysisReport analyze_case(const sim::ScenarioCase& scenario, const AnalysisPoint& at) {
  AnalysisReport r;
  r.lin = linearize(scenario, at);
  const LinearLoop& L = r.lin.loop;
  r.continuous = continuous_delay_margin(L.A, L.B, L.C);
  r.sampled = discrete_delay_margin(L.Phi, L.Gamma, L.Cd, r.lin.control_period);
  const int n_samples = static_cast<int>(std::lround(r.lin.dead_time / r.lin.control_period));
  const Eigen::Index states = shift_register_states(L.Phi, L.Cd, n_samples);
  if (states <= kMaxDirectCheckStates) {
    const cd root = discrete_dominant_root(L.Phi, L.Gamma, L.Cd, n_samples, r.sampled.roots_at_rest);
    r.configured_spectral_radius = std::abs(root);
    r.configured_stable = r.configured_spectral_radius < 1.0;
    r.configured_frequency_hz = std::abs(std::arg(root)) / (2.0 * M_PI * r.lin.control_period);
  } else {
    // the margin's verdict: stable before the first crossing (later stability switches are not searched for)
    r.configured_spectral_radius = std::numeric_limits<double>::quiet_NaN();
    r.configured_frequency_hz = std::numeric_limits<double>::quiet_NaN();
    r.configured_stable = r.sampled.kind == DelayMargin::Kind::kDelayIndependent ||
                          (r.sampled.kind == DelayMargin::Kind::kFinite && r.lin.dead_time < r.sampled.margin);
    r.lin.notes.push_back(fmt::format(
        "the configured dead time is {} control periods: the direct check at it ({} states, more than {}) is "
        "skipped and the verdict follows from the margin",
        n_samples, states, kMaxDirectCheckStates));
  }
  r.stick_slip = !r.configured_stable && r.lin.op.regime == ContactRegime::kSticking;
  if (r.stick_slip) {
    r.lin.notes.push_back(
        std::isnan(r.configured_frequency_hz)
            ? std::string("the sticking contact's loop is unstable at the configured dead time: its mode grows until "
                          "the friction slips at mu_k F_n, a stick-slip limit cycle bounded by the friction")
            : fmt::format("the sticking contact's loop is unstable at the configured dead time: its {:.1f} Hz mode "
                          "grows until the friction slips at mu_k F_n, a stick-slip limit cycle near {:.1f} Hz "
                          "bounded by the friction (the linear model gives its frequency, not its amplitude)",
                          r.configured_frequency_hz, r.configured_frequency_hz));
  }

  // poles of the continuous loop at T = 0, each assigned to the axis of largest participation
  const Eigen::MatrixXd Acl = L.A + L.B * L.C;
  Eigen::EigenSolver<Eigen::MatrixXd> es(Acl, true);
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::MatrixXcd W = V.inverse();
  const int n = static_cast<int>(r.lin.axis_names.size());
  r.axes.resize(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) {
    AxisReport& ax = r.axes[static_cast<std::size_t>(a)];
    ax.axis = r.lin.axis_names[static_cast<std::size_t>(a)];
    ax.force_loop = r.lin.force_loop_axis[static_cast<std::size_t>(a)];
    ax.task_inertia = 1.0 / r.lin.op.inverse_task_inertia(a, a);
  }
  // the roots at rest are the free modes: the note counts them, no axis lists them
  const double rest = rest_tolerance(es.eigenvalues());
  for (Eigen::Index i = 0; i < Acl.rows(); ++i) {
    cd pole = es.eigenvalues()[i];
    if (std::abs(pole) <= rest) continue;
    if (std::abs(pole.imag()) < 1e-6 * std::abs(pole)) pole = cd(pole.real(), 0.0);  // a numerically split double root
    std::vector<double> part(static_cast<std::size_t>(n), 0.0);
    for (Eigen::Index j = 0; j < Acl.rows(); ++j) {
      const int axis = L.state_axis[static_cast<std::size_t>(j)];
      if (axis >= 0) part[static_cast<std::size_t>(axis)] += std::abs(V(j, i) * W(i, j));
    }
    // a joint-space arm: the tool's coordinates dx = J dq (loop_matrices.h)
    for (Eigen::Index k = 0; k < L.task_rows.rows(); ++k) {
      const cd p =
          (L.task_rows.row(k).cast<cd>() * V.col(i)).value() * (W.row(i) * L.task_cols.col(k).cast<cd>()).value();
      part[static_cast<std::size_t>(L.task_row_axis[static_cast<std::size_t>(k)])] += std::abs(p);
    }
    const int best = static_cast<int>(std::max_element(part.begin(), part.end()) - part.begin());
    r.axes[static_cast<std::size_t>(best)].poles.push_back(pole);
  }
  if (r.continuous.roots_at_rest > 0) r.lin.notes.push_back(free_modes_note(r.continuous.roots_at_rest));
  for (AxisReport& ax : r.axes) {
    std::sort(ax.poles.begin(), ax.poles.end(),
              [](cd x, cd y) { return x.real() > y.real() || (x.real() == y.real() && x.imag() > y.imag()); });
    if (ax.poles.empty()) continue;
    ax.dominant = ax.poles.front();
    ax.dominant_damping_ratio = std::abs(ax.dominant) > 0.0 ? -ax.dominant.real() / std::abs(ax.dominant) : 0.0;
    for (const cd& p : ax.poles) {
      if (std::abs(p.imag()) > 1e-9 * std::abs(p))
        ax.least_damping_ratio = std::min(ax.least_damping_ratio, -p.real() / std::abs(p));
    }
  }
  return r;
}

std::string report_text(const std::vector<AnalysisReport>& reports) {
  std::string out;
  for (const AnalysisReport& r : reports) {
    const LinearizedCase& l = r.lin;
    out += fmt::format("{} — case {}\n", l.source, l.case_name);
    out += "  operating point: tool (";
    for (std::size_t a = 0; a < l.axis_names.size(); ++a)
      out +=
          fmt::format("{}{} {:.5f}", a ? ", " : "", l.axis_names[a], l.op.tool_position[static_cast<Eigen::Index>(a)]);
    out += ") m, joints (";
    for (Eigen::Index j = 0; j < l.op.joint_positions.size(); ++j)
      out += fmt::format("{}{:.4f}", j ? ", " : "", l.op.joint_positions[j]);
    if (l.op.object.empty()) {
      out += ") rad, in free space (no contact)\n";
    } else {
      out += fmt::format(") rad, pressing '{}' with (", l.op.object);
      for (std::size_t a = 0; a < l.axis_names.size(); ++a)
        out += fmt::format("{}{} {:.3f}", a ? ", " : "", l.axis_names[a],
                           l.op.contact_force[static_cast<Eigen::Index>(a)]);
      out += fmt::format(") N, penetration {:.3f} mm", l.op.penetration * 1e3);
      if (l.op.regime != ContactRegime::kFrictionless) {
        out += fmt::format(", contact {} ({:.3f} N along the surface, mu_s F_n = {:.3f} N)", regime_name(l.op.regime),
                           l.op.tangential_force, l.op.friction_limit);
      }
      out += "\n";
    }
    out += fmt::format(
        "  dead time: {:.1f} ms configured; control period {:.1f} ms; sensor low-pass {}\n", l.dead_time * 1e3,
        l.control_period * 1e3,
        l.sensor_time_constant > 0.0 ? fmt::format("tau = {:.2f} ms", l.sensor_time_constant * 1e3) : "none");
    for (const AxisReport& ax : r.axes) {
      out += fmt::format("  axis {}: task inertia {:.3f} kg; {}\n", ax.axis, ax.task_inertia,
                         ax.force_loop ? "force loop (delayed contact force feeds back)"
                                       : "no delayed force feeds back: delay-independent");
      out += "    poles without delay [1/s]:";
      for (const cd& p : ax.poles) {
        if (p.imag() < -1e-12) continue;  // show each pair once
        out += std::abs(p.imag()) > 1e-12 ? fmt::format(" {:.4g}±{:.4g}j", p.real(), p.imag())
                                          : fmt::format(" {:.4g}", p.real());
      }
      out += fmt::format("\n    dominant pole {:.4g}{:+.4g}j, damping ratio {:.3f} (least damped {:.3f})\n",
                         ax.dominant.real(), std::abs(ax.dominant.imag()), ax.dominant_damping_ratio,
                         ax.least_damping_ratio);
      if (ax.force_loop) {
        out += fmt::format("    delay margin: {} (sampled 1 kHz loop); continuous-time model: {}\n",
                           margin_text(r.sampled), margin_text(r.continuous));
      }
    }
    const bool finite = r.sampled.kind == DelayMargin::Kind::kFinite;
    const std::string near_hz = std::isnan(r.configured_frequency_hz)
                                    ? std::string()
                                    : fmt::format(" near {:.1f} Hz", r.configured_frequency_hz);
    out += fmt::format(
        "  verdict: the configured dead time {:.1f} ms is {} ({})\n", l.dead_time * 1e3,
        r.configured_stable
            ? (!finite ? std::string("stable")
               : l.dead_time <= r.sampled.margin
                   ? fmt::format("inside the margin ({:.0f}% of it)", 100.0 * l.dead_time / r.sampled.margin)
                   : fmt::format("stable again beyond the margin's first crossing at {:.2f} ms (a "
                                 "stability switch: unstable over some dead times in between)",
                                 r.sampled.margin * 1e3))
        : r.stick_slip ? "OUTSIDE the margin: the sticking contact oscillates into a stick-slip limit cycle" + near_hz
                       : std::string("OUTSIDE the margin: the loop oscillates"),
        std::isnan(r.configured_spectral_radius)
            ? std::string("from the margin")
            : fmt::format("sampled loop spectral radius {:.5f}", r.configured_spectral_radius));
    for (const auto& note : l.notes) out += "  note: " + note + "\n";
  }
  return out;
}

std::string report_json(const std::vector<AnalysisReport>& reports) {
  std::string out = "{\n  \"cases\": [";
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const AnalysisReport& r = reports[k];
    const LinearizedCase& l = r.lin;
    out += k ? ",\n    {" : "\n    {";
    out +=
        fmt::format("\n      \"scenario\": {},\n      \"case\": {},", json_string(l.source), json_string(l.case_name));
    out += fmt::format(
        "\n      \"control_period_s\": {},\n      \"dead_time_s\": {},\n      \"sensor_time_constant_s\": {},",
        json_number(l.control_period), json_number(l.dead_time), json_number(l.sensor_time_constant));
    out += "\n      \"operating_point\": {\"tool_position\": {";
    for (std::size_t a = 0; a < l.axis_names.size(); ++a)
      out += fmt::format("{}{}: {}", a ? ", " : "", json_string(l.axis_names[a]),
                         json_number(l.op.tool_position[static_cast<Eigen::Index>(a)]));
    out += "}, \"contact_force\": {";
    for (std::size_t a = 0; a < l.axis_names.size(); ++a)
      out += fmt::format("{}{}: {}", a ? ", " : "", json_string(l.axis_names[a]),
                         json_number(l.op.contact_force[static_cast<Eigen::Index>(a)]));
    out += "}, \"joint_positions\": [";
    for (Eigen::Index j = 0; j < l.op.joint_positions.size(); ++j)
      out += (j ? ", " : "") + json_number(l.op.joint_positions[j]);
    out += fmt::format(
        "], \"object\": {}, \"penetration_m\": {}, \"contact_regime\": {}, \"tangential_force_N\": {}, "
        "\"friction_limit_N\": {}}},",
        l.op.object.empty() ? std::string("null") : json_string(l.op.object), json_number(l.op.penetration),
        l.op.object.empty() ? std::string("null") : json_string(regime_name(l.op.regime)),
        json_number(l.op.tangential_force), json_number(l.op.friction_limit));
    out += fmt::format("\n      \"sampled\": {},\n      \"continuous\": {},", margin_json(r.sampled),
                       margin_json(r.continuous));
    out += fmt::format("\n      \"configured_dead_time_stable\": {},\n      \"configured_spectral_radius\": {},",
                       r.configured_stable ? "true" : "false", json_number(r.configured_spectral_radius));
    out += fmt::format("\n      \"stick_slip_limit_cycle\": {},\n      \"stick_slip_frequency_hz\": {},",
                       r.stick_slip ? "true" : "false",
                       r.stick_slip ? json_number(r.configured_frequency_hz) : std::string("null"));
    out += "\n      \"axes\": [";
    for (std::size_t a = 0; a < r.axes.size(); ++a) {
      const AxisReport& ax = r.axes[a];
      const bool loop = ax.force_loop;
      const bool indep = !loop || r.sampled.kind == DelayMargin::Kind::kDelayIndependent;
      out += a ? ",\n        {" : "\n        {";
      out += fmt::format(
          "\"axis\": {}, \"force_loop\": {}, \"delay_independent\": {}, \"delay_margin_s\": {}, "
          "\"continuous_delay_margin_s\": {}, \"configured_dead_time_inside\": {}, ",
          json_string(ax.axis), loop ? "true" : "false", indep ? "true" : "false",
          indep ? std::string("null") : json_number(r.sampled.margin),
          !loop || r.continuous.kind == DelayMargin::Kind::kDelayIndependent ? std::string("null")
                                                                             : json_number(r.continuous.margin),
          !loop || r.configured_stable ? "true" : "false");
      out += fmt::format(
          "\"task_inertia_kg\": {}, \"dominant_pole\": [{}, {}], \"dominant_damping_ratio\": {}, \"least_damping_ratio\": {}, \"poles\": [",
          json_number(ax.task_inertia), json_number(ax.dominant.real()), json_number(std::abs(ax.dominant.imag())),
          json_number(ax.dominant_damping_ratio), json_number(ax.least_damping_ratio));
      for (std::size_t i = 0; i < ax.poles.size(); ++i)
        out +=
            fmt::format("{}[{}, {}]", i ? ", " : "", json_number(ax.poles[i].real()), json_number(ax.poles[i].imag()));
      out += "]}";
    }
    out += "\n      ],\n      \"notes\": [";
    for (std::size_t i = 0; i < l.notes.size(); ++i) out += (i ? ", " : "") + json_string(l.notes[i]);
    out += "]\n    }";
  }
  return out + "\n  ]\n}\n";
}

}  // namespace mvdc::analysis
