#include "framework/registry.h"

#include <fmt/format.h>

namespace mvdc {

void BuildContext::error(std::string_view param, std::string message) const {
  if (const ParamValue* v = params.find(param)) {
    diagnostics.error(v->given ? v->mark : config.mark(), v->path, std::move(message));
  } else {
    diagnostics.error(config.mark(), config.child_path(param), std::move(message));
  }
}

Registry::Registry(const Registry& other) : origin_(other.origin_) {
  for (const auto& t : other.node_types_) node_types_.push_back(std::make_unique<NodeType>(*t));
  for (const auto& t : other.force_types_) force_types_.push_back(std::make_unique<VirtualForceType>(*t));
}

Registry& Registry::operator=(const Registry& other) {
  if (this != &other) *this = Registry(other);
  return *this;
}

void Registry::add_node_type(NodeType type) {
  if (const NodeType* existing = find_node_type(type.name)) {
    throw DuplicateTypeError(fmt::format("node type '{}' is already registered (by {})", type.name, existing->origin));
  }
  type.origin = origin_;
  node_types_.push_back(std::make_unique<NodeType>(std::move(type)));
}

void Registry::add_virtual_force_type(VirtualForceType type) {
  if (const VirtualForceType* existing = find_virtual_force_type(type.name)) {
    throw DuplicateTypeError(
        fmt::format("virtual force type '{}' is already registered (by {})", type.name, existing->origin));
  }
  type.origin = origin_;
  force_types_.push_back(std::make_unique<VirtualForceType>(std::move(type)));
}

const NodeType* Registry::find_node_type(std::string_view name) const {
  for (const auto& t : node_types_)
    if (t->name == name) return t.get();
  return nullptr;
}

const VirtualForceType* Registry::find_virtual_force_type(std::string_view name) const {
  for (const auto& t : force_types_)
    if (t->name == name) return t.get();
  return nullptr;
}

std::vector<std::string> Registry::node_type_names() const {
  std::vector<std::string> out;
  for (const auto& t : node_types_) out.push_back(t->name);
  return out;
}

std::vector<std::string> Registry::virtual_force_type_names() const {
  std::vector<std::string> out;
  for (const auto& t : force_types_) out.push_back(t->name);
  return out;
}

}  // namespace mvdc
