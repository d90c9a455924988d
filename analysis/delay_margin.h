// Delay margin of a linear loop closed through one dead time (docs/analysis.md).
//
// Continuous time:  x' = A x + B u,  y = C x,  u(t) = y(t - T)      (u, y: m-vectors)
//   characteristic function  det(sI - A) det(I - e^{-sT} H(s)) = P(s) + Q(s) e^{-sT} (m = 1),
//   H(s) = C (sI - A)^-1 B. A root on the imaginary axis s = j w needs e^{jwT} to be an eigenvalue
//   of H(jw): |lambda(H(jw))| = 1 (the crossing frequencies; for m = 1 the roots of
//   |P(jw)|^2 - |Q(jw)|^2) and T = (arg lambda + 2 pi k) / w. The smallest such T >= 0 is where a
//   loop that is stable at T = 0 first loses stability.
// Discrete time:  x[k+1] = Phi x[k] + Gamma u[k],  y[k] = C x[k],  u[k] = y[k - n]
//   the same on the unit circle z = e^{j theta}: |lambda(H(e^{j theta}))| = 1, n = arg lambda / theta.
// Roots at rest: a root of the loop at s = 0 (z = 1) stays there for every dead time (e^{-sT} = 1
// there, z^{-n} = 1). They are the loop's free modes — motion that no stiffness holds, such as a
// 7-joint arm's null-space self-motion without posture_stiffness: neutral (it drifts, it does not
// oscillate), so the stability checks leave them out and count them (docs/analysis.md).
#pragma once

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace mvdc::analysis {

struct Crossing {
  double frequency = 0.0;  ///< w, rad/s (continuous) or theta / dt (discrete)
  double delay = 0.0;      ///< smallest T >= 0 at which the root sits at j w, s
};

struct DelayMargin {
  enum class Kind {
    kFinite,                ///< stable at T = 0, loses stability at `margin`
    kDelayIndependent,      ///< stable at T = 0 and no crossing: stable for every T
    kUnstableWithoutDelay,  ///< unstable already at T = 0 (margin = 0)
  };
  Kind kind = Kind::kDelayIndependent;
  double margin = std::numeric_limits<double>::infinity();      ///< s
  double frequency = std::numeric_limits<double>::quiet_NaN();  ///< rad/s of the destabilizing root
  std::vector<Crossing> crossings;                              ///< every imaginary-axis crossing found, by frequency
  int roots_at_rest = 0;  ///< roots of the loop at T = 0 at rest (s = 0, z = 1): left out of the checks
};

std::string kind_name(DelayMargin::Kind kind);

/// The tolerance within which a root s (1/s) of a loop is at rest: 1e-7 max(1, max |s_i|) over the
/// loop's roots `s` (a double root at rest splits by about sqrt(machine epsilon) of the largest).
double rest_tolerance(const Eigen::VectorXcd& s);

/// Eigenvalues of A + B C (the loop at T = 0).
Eigen::VectorXcd closed_loop_poles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C);

/// Continuous-time delay margin. Frequencies are scanned on a log grid spanning the open- and
/// closed-loop pole magnitudes (x1e-4 .. x1e3) and refined by bisection.
DelayMargin continuous_delay_margin(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C);

/// Discrete-time delay margin of the sampled loop with period dt: margin = n_c dt with n_c the
/// (fractional) smallest delay in samples at which a root reaches the unit circle.
DelayMargin discrete_delay_margin(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma, const Eigen::MatrixXd& C,
                                  double dt);

/// Largest |z| of the sampled loop closed through exactly n samples of delay (augmented
/// shift-register model), without its `at_rest` roots nearest z = 1 (DelayMargin::roots_at_rest):
/// < 1 means stable.
double discrete_spectral_radius(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma, const Eigen::MatrixXd& C,
                                int n, int at_rest = 0);

/// The states of discrete_spectral_radius's model, N + n m: its eigenvalue problem costs O(states^3).
Eigen::Index shift_register_states(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& C, int n);

/// The largest shift-register model the direct check solves (about a second on one core); a dead
/// time beyond it (a unit slip: seconds for milliseconds) takes its verdict from the margin.
inline constexpr Eigen::Index kMaxDirectCheckStates = 600;

/// The root of largest |z| of that loop (its angle / (2 pi dt) is the frequency of the mode that
/// grows when the radius is above 1, Hz).
std::complex<double> discrete_dominant_root(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma,
                                            const Eigen::MatrixXd& C, int n, int at_rest = 0);

}  // namespace mvdc::analysis
