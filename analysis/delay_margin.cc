#include "analysis/delay_margin.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace mvdc::analysis {

namespace {

using cd = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kPointsPerDecade = 160;

// Eigenvalues of the loop transfer matrix at one point, sorted by decreasing magnitude.
using Evaluate = std::function<Eigen::VectorXcd(double)>;

Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXcd& H) {
  Eigen::VectorXcd l;
  if (H.rows() == 1) {
    l = H.diagonal();
  } else {
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(H, false);
    l = es.eigenvalues();
  }
  std::vector<cd> v(l.data(), l.data() + l.size());
  std::sort(v.begin(), v.end(), [](cd a, cd b) { return std::abs(a) > std::abs(b); });
  return Eigen::Map<Eigen::VectorXcd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

double wrap_phase(double phase) {
  double p = std::fmod(phase, kTwoPi);
  if (p < 0.0) p += kTwoPi;
  if (p > kTwoPi - 1e-12) p = 0.0;
  return p;
}

// Scans `log10 f` from lo to hi for sign changes of |lambda_i| - 1 and refines each by bisection;
// returns (frequency, eigenvalue) pairs.
std::vector<std::pair<double, cd>> find_unit_crossings(const Evaluate& eval, double lo, double hi) {
  std::vector<std::pair<double, cd>> out;
  const double a = std::log10(lo), b = std::log10(hi);
  const int points = std::max(50, static_cast<int>(std::ceil((b - a) * kPointsPerDecade)));
  Eigen::VectorXcd prev = eval(lo);
  double prev_f = lo;
  for (int k = 1; k <= points; ++k) {
    const double f = k == points ? hi : std::pow(10.0, a + (b - a) * k / points);
    Eigen::VectorXcd cur = eval(f);
    for (Eigen::Index i = 0; i < std::min(prev.size(), cur.size()); ++i) {
      const double g0 = std::abs(prev[i]) - 1.0, g1 = std::abs(cur[i]) - 1.0;
      if (!std::isfinite(g0) || !std::isfinite(g1) || (g0 > 0.0) == (g1 > 0.0)) continue;
      double l = prev_f, r = f, gl = g0;
      for (int it = 0; it < 80; ++it) {
        const double m = std::sqrt(l * r);
        const double gm = std::abs(eval(m)[i]) - 1.0;
        if ((gm > 0.0) == (gl > 0.0)) {
          l = m;
          gl = gm;
        } else {
          r = m;
        }
        if (r / l - 1.0 < 1e-13) break;
      }
      const double fc = std::sqrt(l * r);
      out.emplace_back(fc, eval(fc)[i]);
    }
    prev = std::move(cur);
    prev_f = f;
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  return out;
}

void frequency_range(const Eigen::VectorXcd& s_poles, double& lo, double& hi) {
  double mn = std::numeric_limits<double>::infinity(), mx = 0.0;
  for (const cd& p : s_poles) {
    const double m = std::abs(p);
    if (!(m > 1e-9) || !std::isfinite(m)) continue;
    mn = std::min(mn, m);
    mx = std::max(mx, m);
  }
  if (!(mx > 0.0)) {
    mn = 1.0;
    mx = 1.0;
  }
  lo = mn * 1e-4;
  hi = mx * 1e3;
}

// s = log(z) / dt of sampled roots, 1/s (z = 0: infinite, as far from rest as a root can be)
Eigen::VectorXcd equivalent_s(const Eigen::VectorXcd& z, double dt) {
  Eigen::VectorXcd s(z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i)
    s[i] = std::abs(z[i]) > 1e-300 ? std::log(z[i]) / dt : cd(-std::numeric_limits<double>::infinity());
  return s;
}

}  // namespace

double rest_tolerance(const Eigen::VectorXcd& s) {
  double scale = 1.0;
  for (const cd& p : s)
    if (std::isfinite(std::abs(p))) scale = std::max(scale, std::abs(p));
  return 1e-7 * scale;
}

std::string kind_name(DelayMargin::Kind kind) {
  switch (kind) {
    case DelayMargin::Kind::kFinite: return "finite";
    case DelayMargin::Kind::kDelayIndependent: return "delay_independent";
    case DelayMargin::Kind::kUnstableWithoutDelay: return "unstable_without_delay";
  }
  return "?";
}

Eigen::VectorXcd closed_loop_poles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A + B * C, false);
  return es.eigenvalues();
}

DelayMargin continuous_delay_margin(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C) {
  DelayMargin r;
  const Eigen::Index n = A.rows();
  const Eigen::VectorXcd cl = closed_loop_poles(A, B, C);
  const double rest = rest_tolerance(cl);
  double scale = 1.0, worst = -std::numeric_limits<double>::infinity();
  for (const cd& p : cl) {
    scale = std::max(scale, std::abs(p));
    if (std::abs(p) <= rest) {
      ++r.roots_at_rest;
    } else {
      worst = std::max(worst, p.real());
    }
  }
  Eigen::VectorXcd all(2 * n);
  all << Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues(), cl;
  double lo = 0.0, hi = 0.0;
  frequency_range(all, lo, hi);
  const Eigen::MatrixXcd Ac = A.cast<cd>(), Bc = B.cast<cd>(), Cc = C.cast<cd>();
  const Evaluate eval = [&](double w) {
    Eigen::MatrixXcd sI_A = -Ac;
    sI_A.diagonal().array() += cd(0.0, w);
    const Eigen::MatrixXcd H = Cc * sI_A.partialPivLu().solve(Bc);
    return sorted_eigenvalues(H);
  };
  for (const auto& [w, lambda] : find_unit_crossings(eval, lo, hi)) {
    r.crossings.push_back({w, wrap_phase(std::arg(lambda)) / w});
  }
  if (worst > 1e-7 * scale) {
    r.kind = DelayMargin::Kind::kUnstableWithoutDelay;
    r.margin = 0.0;
    return r;
  }
  for (const Crossing& c : r.crossings) {
    if (c.delay < r.margin) {
      r.margin = c.delay;
      r.frequency = c.frequency;
    }
  }
  r.kind = std::isfinite(r.margin) ? DelayMargin::Kind::kFinite : DelayMargin::Kind::kDelayIndependent;
  return r;
}

DelayMargin discrete_delay_margin(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma, const Eigen::MatrixXd& C,
                                  double dt) {
  DelayMargin r;
  const Eigen::Index n = Phi.rows();
  const Eigen::VectorXcd cl = closed_loop_poles(Phi, Gamma, C);
  const Eigen::VectorXcd cl_s = equivalent_s(cl, dt);
  const double rest = rest_tolerance(cl_s);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < cl.size(); ++i) {
    if (std::abs(cl_s[i]) <= rest) {
      ++r.roots_at_rest;
    } else {
      worst = std::max(worst, std::abs(cl[i]));
    }
  }
  // theta range from the poles' equivalent s = log(z) / dt
  Eigen::VectorXcd all(2 * n);
  all << Eigen::EigenSolver<Eigen::MatrixXd>(Phi, false).eigenvalues(), cl;
  const Eigen::VectorXcd s = equivalent_s(all, 1.0);
  double lo = 0.0, hi = 0.0;
  frequency_range(s, lo, hi);
  lo = std::clamp(lo, 1e-12, 1e-2);
  hi = std::numbers::pi;
  const Eigen::MatrixXcd Pc = Phi.cast<cd>(), Gc = Gamma.cast<cd>(), Cc = C.cast<cd>();
  const Evaluate eval = [&](double theta) {
    Eigen::MatrixXcd zI_P = -Pc;
    zI_P.diagonal().array() += std::polar(1.0, theta);
    const Eigen::MatrixXcd H = Cc * zI_P.partialPivLu().solve(Gc);
    return sorted_eigenvalues(H);
  };
  for (const auto& [theta, lambda] : find_unit_crossings(eval, lo, hi)) {
    r.crossings.push_back({theta / dt, wrap_phase(std::arg(lambda)) / theta * dt});
  }
  if (worst > 1.0 + 1e-9) {
    r.kind = DelayMargin::Kind::kUnstableWithoutDelay;
    r.margin = 0.0;
    return r;
  }
  for (const Crossing& c : r.crossings) {
    if (c.delay < r.margin) {
      r.margin = c.delay;
      r.frequency = c.frequency;
    }
  }
  r.kind = std::isfinite(r.margin) ? DelayMargin::Kind::kFinite : DelayMargin::Kind::kDelayIndependent;
  return r;
}

Eigen::Index shift_register_states(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& C, int n) {
  return Phi.rows() + std::max(n, 0) * C.rows();
}

std::complex<double> discrete_dominant_root(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma,
                                            const Eigen::MatrixXd& C, int n, int at_rest) {
  const Eigen::Index N = Phi.rows(), m = C.rows();
  Eigen::VectorXcd z;
  if (n <= 0) {
    z = closed_loop_poles(Phi, Gamma, C);
  } else {
    // state [x; d_1 .. d_n], d_j = y[k - j]; u[k] = d_n; d_1' = C x; d_j' = d_{j-1}
    const Eigen::Index M = shift_register_states(Phi, C, n);
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(M, M);
    F.topLeftCorner(N, N) = Phi;
    F.block(0, N + (n - 1) * m, N, m) = Gamma;
    F.block(N, 0, m, N) = C;
    for (int j = 1; j < n; ++j) F.block(N + j * m, N + (j - 1) * m, m, m).setIdentity();
    Eigen::EigenSolver<Eigen::MatrixXd> es(F, false);
    z = es.eigenvalues();
  }
  // the roots at rest stay at z = 1 for every delay: leave out the `at_rest` nearest it
  std::vector<Eigen::Index> order(static_cast<std::size_t>(z.size()));
  for (Eigen::Index i = 0; i < z.size(); ++i) order[static_cast<std::size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return std::abs(z[a] - 1.0) < std::abs(z[b] - 1.0); });
  const std::size_t skip = std::min(order.size() - 1, static_cast<std::size_t>(std::max(at_rest, 0)));
  Eigen::Index best = order[skip];
  for (std::size_t k = skip + 1; k < order.size(); ++k) {
    const Eigen::Index i = order[k];
    if (std::abs(z[i]) > std::abs(z[best]) || (std::abs(z[i]) == std::abs(z[best]) && z[i].imag() > z[best].imag()))
      best = i;
  }
  return z[best];
}

double discrete_spectral_radius(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma, const Eigen::MatrixXd& C,
                                int n, int at_rest) {
  return std::abs(discrete_dominant_root(Phi, Gamma, C, n, at_rest));
}

}  // namespace mvdc::analysis
