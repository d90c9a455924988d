// The registry of node and virtual-force types. The core knows no type: the built-ins are added
// by register_builtins (layers/builtins.h, library mvdc_builtins, above the core), plugins add
// theirs from a shared library (plugin_loader.h).
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "framework/node.h"
#include "framework/param_decl.h"
#include "framework/virtual_force.h"

namespace mvdc {

struct TaskFrame;

/// What a factory gets to build one node or virtual force.
struct BuildContext {
  const ParamValues& params;                   ///< resolved, validated against the declaration
  const std::vector<std::string>& axis_names;  ///< the node's axes, e.g. {"x", "z"}
  double control_period;                       ///< s
  Diagnostics& diagnostics;                    ///< report type-specific errors here
  const ConfigNode& config;                    ///< the YAML mapping, for marks and paths
  const std::string& name;                     ///< node name, or "node.force" for a force
  const TaskFrame* task_frame = nullptr;       ///< the graph's task frame (nodes only; null: not rotated)

  int axes() const { return static_cast<int>(axis_names.size()); }
  /// Reports an error at parameter `param` (or at the mapping when it was not given).
  void error(std::string_view param, std::string message) const;
};

using NodeFactory = std::function<std::unique_ptr<Node>(const BuildContext&)>;
using VirtualForceFactory = std::function<std::unique_ptr<VirtualForce>(const BuildContext&)>;

struct NodeType {
  std::string name;
  std::string summary;  ///< one line for the reference
  NodeRole role = NodeRole::kVirtual;
  std::vector<ParamDecl> params;
  NodeFactory make;  ///< returns null after reporting to ctx.diagnostics
  std::string origin = "built-in";
};

struct VirtualForceType {
  std::string name;
  std::string summary;
  std::vector<ParamDecl> params;
  VirtualForceFactory make;
  std::string origin = "built-in";
};

/// Thrown when a type name is registered twice.
class DuplicateTypeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Registry {
 public:
  Registry() = default;
  /// Copies every type (a graph extends a copy of its caller's registry with its plugins'). A
  /// plugin's types are only usable while that plugin is loaded.
  Registry(const Registry& other);
  Registry& operator=(const Registry& other);
  Registry(Registry&&) noexcept = default;
  Registry& operator=(Registry&&) noexcept = default;
  ~Registry() = default;

  void add_node_type(NodeType type);                   ///< throws DuplicateTypeError
  void add_virtual_force_type(VirtualForceType type);  ///< throws DuplicateTypeError

  const NodeType* find_node_type(std::string_view name) const;
  const VirtualForceType* find_virtual_force_type(std::string_view name) const;
  std::vector<std::string> node_type_names() const;
  std::vector<std::string> virtual_force_type_names() const;
  const std::vector<std::unique_ptr<NodeType>>& node_types() const { return node_types_; }
  const std::vector<std::unique_ptr<VirtualForceType>>& virtual_force_types() const { return force_types_; }

  /// Origin given to types added from now on ("built-in", or a plugin's path).
  void set_origin(std::string origin) { origin_ = std::move(origin); }

 private:
  std::vector<std::unique_ptr<NodeType>> node_types_;
  std::vector<std::unique_ptr<VirtualForceType>> force_types_;
  std::string origin_ = "built-in";
};

}  // namespace mvdc
