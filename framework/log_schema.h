// The one declaration of the trace / robot-state log columns (trace.csv, a Recorder's LoopRow, the
// log `mvdc replay` reads): each family of columns once, with its name, index, unit, when it is
// present and what it holds. The trace writer (runner/), LoopRow and the replay reader build
// and look up their column names from these; docs/scenarios.md's column tables are generated from
// them (columns_markdown, a test keeps the page equal). Each writer chooses its own order.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mvdc::log_schema {

/// How a family's column names are formed from its name.
enum class Index {
  kSingle,          ///< the name itself: `t`
  kAxis,            ///< NAME.<axis>, the graph's axes: `ee.x`
  kJoint,           ///< NAME.<j>, j = 1 … joints: `q.1`
  kAxisJoint,       ///< NAME.<axis>.<j>: `J.z.2`
  kComponent,       ///< NAME.<c>, c one of the family's components: `wrench.fx`
  kComponentJoint,  ///< NAME.<c>.<j>: `J_angular.x.1`
  kChannel,         ///< NAME.<i>, i = 0 … channels − 1: `proximity.0`
  kGraph,           ///< names the graph gives (its nodes, forces, observables); NAME is the pattern
};

/// Which table of docs/scenarios.md a family is listed in.
enum class Table { kTrace, kRobotState };

struct Family {
  std::string_view name;
  Index index;
  std::span<const std::string_view> components;  ///< kComponent, kComponentJoint
  std::string_view unit;                         ///< "" when it has none
  std::string_view when;                         ///< "" when always present
  std::string_view description;
  Table table = Table::kTrace;
};

/// What a family's columns range over.
struct Shape {
  const std::vector<std::string>* axes = nullptr;
  int joints = 0;
  int channels = 0;
};

// clang-format off
extern const Family kT, kEe, kEeVelocity, kFExt, kFExtMoment, kFSensed, kFFriction, kEeWorld, kFExtWorld, kWrench,
    kNodePosition, kForceValue, kObservable, kFCmd, kTau, kQCmd, kDqCmd, kProximity, kContact, kFaults,
    kLimits, kPhase, kManipulability,
    kQ, kDq, kJ, kEeVelocityWorld, kFSensedWorld, kOrientation, kAngularVelocity, kJAngular, kForceSample;
// clang-format on

/// Every family, in the order of docs/scenarios.md's tables.
std::span<const Family* const> families();

/// "NAME." (the prefix of every column of an indexed family).
std::string prefix(const Family& f);
/// NAME.<c> for one component, NAME.<c>. for a kComponentJoint family's component.
std::string component(const Family& f, std::size_t c);
/// Appends the family's column names for `shape` to `out` (none for kGraph).
void append(std::vector<std::string>& out, const Family& f, const Shape& shape);
/// The family's column names for `shape`.
std::vector<std::string> names(const Family& f, const Shape& shape);

/// `page` with the lines between the line `begin` (with its newline) and the next
/// `<!-- end generated -->` line replaced by `table`: how a generated table sits in a doc page.
/// Throws std::invalid_argument when a marker is missing.
std::string with_generated_block(std::string page, std::string_view begin, const std::string& table);
/// One table of docs/scenarios.md: | column | unit | present | meaning |.
std::string columns_markdown(Table table);
/// `page` (docs/scenarios.md) with the lines between each `<!-- generated: trace columns -->` /
/// `<!-- generated: robot state columns -->` line and the next `<!-- end generated -->` replaced by
/// that table. Throws std::invalid_argument when a marker is missing.
std::string with_generated_tables(std::string_view page);

}  // namespace mvdc::log_schema
