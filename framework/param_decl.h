// Declared parameters: each node and virtual-force type declares its YAML keys once (name, kind,
// unit, default, bounds, description); validation, defaults, `mvdc graph` and the YAML reference
// in docs/ all come from that one declaration.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "framework/config_node.h"
#include "framework/types.h"

namespace mvdc {

enum class ParamKind {
  kNumber,      ///< one real number
  kAxisVector,  ///< per task axis: a scalar (broadcast) or a list with one entry per axis
  kAxisMatrix,  ///< axes x axes: a scalar (times I), a per-axis list (diagonal) or a full matrix
  kInteger,
  kBoolean,
  kChoice,     ///< one of a fixed set of names
  kText,       ///< free text (a name, a file path)
  kFixedList,  ///< a list of exactly `size` numbers (e.g. a 3-D point)
  kCustom,     ///< read by its section's own code (a mapping, a list of mappings, a number or
               ///< a list...); `kind_text` says what it is; read_params leaves it to that code
};

enum class Bound {
  kAny,
  kPositive,     ///< > 0 (a matrix: symmetric positive definite)
  kNonNegative,  ///< >= 0 (a matrix: symmetric positive semi-definite)
};

/// Whether the number `v` meets `bound` (kAny: every value).
bool within_bound(double v, Bound bound);
/// The bound as messages say it: "positive", "non-negative" ("" for kAny).
const char* bound_text(Bound bound);

struct ParamDecl {
  std::string name;
  ParamKind kind = ParamKind::kNumber;
  std::string unit;         ///< SI unit, "" for none
  std::string description;  ///< one line for the reference
  bool required = false;
  /// Default value: a number (broadcast for vectors and matrices), a bool, or a choice name.
  /// std::monostate with required = false means "absent unless given".
  std::variant<std::monostate, double, bool, std::string> default_value;
  Bound bound = Bound::kAny;
  std::vector<std::string> choices;  ///< kChoice only
  int size = 0;                      ///< kFixedList: how many numbers
  std::string kind_text;             ///< the kind as the reference shows it, when not the generic one
  /// kInteger, kNumber: an inclusive range ("must be MIN to MAX, found V"), checked after `bound`.
  std::optional<double> min, max;
};

/// The declared keys of one mapping of an input file (a graph's top level, `safety:`, a
/// scenario's `sensors.force`, ...), for validation (MappingReader::declare_keys) and the reference.
struct KeySection {
  std::string path;         ///< as in messages: "safety", "sensors.force", "events[i]"
  std::string description;  ///< a paragraph for the reference
  std::vector<ParamDecl> keys;

  std::vector<std::string> names() const;
  const ParamDecl& key(std::string_view name) const;  ///< throws std::logic_error when not declared
};

/// Fluent helpers for declaring parameters.
ParamDecl number_param(std::string name, std::string unit, std::string description);
ParamDecl axis_vector_param(std::string name, std::string unit, std::string description);
ParamDecl axis_matrix_param(std::string name, std::string unit, std::string description);
ParamDecl integer_param(std::string name, std::string description);
ParamDecl bool_param(std::string name, std::string description);
ParamDecl choice_param(std::string name, std::vector<std::string> choices, std::string description);
ParamDecl text_param(std::string name, std::string description);
ParamDecl fixed_list_param(std::string name, int size, std::string unit, std::string description);
/// A key its section's code reads itself; `kind_text` is shown as its kind ("mapping", ...).
ParamDecl custom_param(std::string name, std::string kind_text, std::string unit, std::string description);
ParamDecl in_range(ParamDecl decl, double min, double max);
/// The default as the reference shows it, for a key whose default is not one number (custom keys).
ParamDecl with_default_text(ParamDecl decl, std::string text);
ParamDecl with_default(ParamDecl decl, double value);
ParamDecl with_default(ParamDecl decl, bool value);
ParamDecl with_default(ParamDecl decl, std::string value);
ParamDecl required(ParamDecl decl);
ParamDecl positive(ParamDecl decl);
ParamDecl non_negative(ParamDecl decl);

/// One resolved parameter value.
struct ParamValue {
  const ParamDecl* decl = nullptr;
  bool present = false;  ///< given or defaulted
  bool given = false;    ///< written in the file
  SourceMark mark;       ///< the value's position (the owning mapping's when defaulted)
  std::string path;      ///< key path
  double number = 0.0;
  long integer = 0;
  bool boolean = false;
  std::string text;  ///< kChoice, kText
  AxisVector vector;
  AxisMatrix matrix;
};

/// The resolved parameters of one node or virtual force, in declaration order.
class ParamValues {
 public:
  ParamValues() = default;
  explicit ParamValues(std::vector<ParamValue> values) : values_(std::move(values)) {}

  const std::vector<ParamValue>& all() const { return values_; }
  const ParamValue* find(std::string_view name) const;
  bool has(std::string_view name) const;  ///< present (given or defaulted)
  bool given(std::string_view name) const;
  double number(std::string_view name) const;
  long integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& choice(std::string_view name) const;
  const AxisVector& vector(std::string_view name) const;
  const AxisMatrix& matrix(std::string_view name) const;
  const SourceMark& mark(std::string_view name) const;
  const std::string& path(std::string_view name) const;

 private:
  const ParamValue& get(std::string_view name) const;
  std::vector<ParamValue> values_;
};

/// Reads the declared parameters from `reader` (marking them as known) for a node of `axes`
/// task axes. Reports wrong types, sizes, bounds and missing required keys to `diagnostics`.
/// kCustom keys are left in `reader` for the caller.
ParamValues read_params(const std::vector<ParamDecl>& decls, MappingReader& reader, int axes, Diagnostics& diagnostics);

/// Text of a value for listings: "0.5", "[0, 10]", "diag(1, 1)", "[[1, 0], [0, 1]]".
std::string format_value(const ParamValue& value);
/// "diag(1, 1)" for a diagonal matrix, "[[1, 0.5], [0.5, 1]]" otherwise.
std::string format_matrix(const AxisMatrix& m);
/// "[0.5, -0.505]"
std::string format_vector(const AxisVector& v);
/// Text of a declaration's default for the reference ("required", "none", "0", "semi_implicit_euler").
std::string format_default(const ParamDecl& decl);
/// Kind as a short text for the reference ("number", "per-axis vector", ...).
std::string kind_name(const ParamDecl& decl);

}  // namespace mvdc
