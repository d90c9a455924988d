// The shape of the tool that touches the environment: a point (the default), a flat disc (a
// polishing pad) whose working face is centred on the tool point and lies in the tool frame's x-y
// plane, its axis the tool frame's z axis (the tool-link frame; the trace's `orientation.*`), or a
// ball (a ball tip) centred on the tool point.
//
// The disc's face is sampled by penalty points (docs/simulator.md §3): its centre with weight 1/2
// and `ring_points` points equally spaced on its rim (radius r) with weight 1/(2 N) each. Every
// point carries the object's contact law with its stiffness and damping times the weight, so that
// a disc pressed flat by a depth d feels K d (as the point tool does), and a disc fully in contact
// tilted by a small angle θ about a diameter feels the moment K (r²/4) θ: the force and the tilt
// stiffness of a uniform pressure over the whole face (∫ (K / π r²) ρ² cos² φ dA = K r² / 4).
// Friction acts per point, each with its own anchor.
//
// The ball is one point, its centre, against the object grown by its radius (sim/point_inside.h):
// it touches when its surface reaches the object's, along the normal through its centre, and its
// contact point, r under the centre along that normal, carries the friction (and so a moment about
// the centre; the normal force passes through it).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace mvdc::sim {

enum class ToolKind { kPoint, kDisc, kSphere };

struct ToolShape {
  ToolKind kind = ToolKind::kPoint;
  double radius = 0.0;   ///< m: the disc's or the ball's radius (> 0); a point's is 0
  int ring_points = 16;  ///< a disc's penalty points on its rim (>= 3)

  bool point() const { return kind == ToolKind::kPoint; }
};

/// One penalty point of a tool.
struct ToolContactPoint {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< m, tool frame, from the tool point
  double weight = 1.0;                               ///< its share of the contact's stiffness and damping
};

/// The tool's penalty points: one at the tool point with weight 1 for a point tool and a ball (its
/// centre), the centre and the rim points for a disc. Throws std::invalid_argument on a radius that
/// is negative or not finite, a disc or ball without a positive radius, a point with one, or a
/// disc with fewer than 3 rim points.
std::vector<ToolContactPoint> tool_contact_points(const ToolShape& tool);

}  // namespace mvdc::sim
