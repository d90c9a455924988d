#include "framework/param_decl.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

namespace mvdc {

bool within_bound(double v, Bound bound) {
  switch (bound) {
    case Bound::kPositive: return v > 0.0;
    case Bound::kNonNegative: return v >= 0.0;
    case Bound::kAny: return true;
  }
  return true;
}

const char* bound_text(Bound bound) {
  switch (bound) {
    case Bound::kPositive: return "positive";
    case Bound::kNonNegative: return "non-negative";
    case Bound::kAny: return "";
  }
  return "";
}

namespace {

ParamDecl make(std::string name, ParamKind kind, std::string unit, std::string description) {
  ParamDecl d;
  d.name = std::move(name);
  d.kind = kind;
  d.unit = std::move(unit);
  d.description = std::move(description);
  return d;
}

std::string format_number(double v) { return fmt::format("{:g}", v); }

// Reads a list of `n` numbers; reports and returns false on a wrong entry.
bool read_number_list(const ConfigNode& node, int n, AxisVector& out, Diagnostics& diagnostics) {
  out.resize(n);
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    auto v = read_number(node.at(static_cast<std::size_t>(i)), diagnostics);
    if (v) out[i] = *v;
    else ok = false;
  }
  return ok;
}

void check_vector_bound(const ParamDecl& decl, const ConfigNode& node, const AxisVector& v, Diagnostics& diagnostics) {
  for (int i = 0; i < v.size(); ++i) {
    if (!within_bound(v[i], decl.bound)) {
      const ConfigNode at = node.is_sequence() ? node.at(static_cast<std::size_t>(i)) : node;
      diagnostics.error(at.mark(), at.path(),
                        fmt::format("must be {}, found {}", bound_text(decl.bound), format_number(v[i])));
      return;
    }
  }
}

void check_matrix_bound(const ParamDecl& decl, const ConfigNode& node, const AxisMatrix& m, bool full,
                        Diagnostics& diagnostics) {
  if (decl.bound == Bound::kAny) return;
  if (!full) {
    AxisVector d = m.diagonal();
    check_vector_bound(decl, node, d, diagnostics);
    return;
  }
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + m.cwiseAbs().maxCoeff())) {
    diagnostics.error(node.mark(), node.path(), "a full matrix must be symmetric");
    return;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(m), Eigen::EigenvaluesOnly);
  const double smallest = eig.eigenvalues().minCoeff();
  const double tol = 1e-12 * (1.0 + m.cwiseAbs().maxCoeff());
  const bool ok = decl.bound == Bound::kPositive ? smallest > tol : smallest >= -tol;
  if (!ok) {
    diagnostics.error(node.mark(), node.path(),
                      fmt::format("must be symmetric positive {}definite, smallest eigenvalue {}",
                                  decl.bound == Bound::kPositive ? "" : "semi-", format_number(smallest)));
  }
}

// "must be MIN to MAX, found V" for a declared range.
void check_range(const ParamDecl& decl, const ConfigNode& node, double v, Diagnostics& diagnostics) {
  if ((decl.min && v < *decl.min) || (decl.max && v > *decl.max)) {
    diagnostics.error(node.mark(), node.path(),
                      fmt::format("must be {} to {}, found {}", format_number(decl.min.value_or(-HUGE_VAL)),
                                  format_number(decl.max.value_or(HUGE_VAL)), format_number(v)));
  }
}

bool read_value(const ParamDecl& decl, const ConfigNode& node, int axes, ParamValue& out, Diagnostics& diagnostics) {
  const std::size_t before = diagnostics.size();
  switch (decl.kind) {
    case ParamKind::kCustom: return false;  // never reached: read_params leaves these keys
    case ParamKind::kText: {
      auto v = read_string(node, diagnostics);
      if (!v) return false;
      out.text = *v;
      break;
    }
    case ParamKind::kFixedList: {
      if (!node.is_sequence() || static_cast<int>(node.size()) != decl.size) {
        diagnostics.error(node.mark(), node.path(),
                          fmt::format("expected a list of {} numbers, found {}", decl.size, node.describe()));
        return false;
      }
      if (!read_number_list(node, decl.size, out.vector, diagnostics)) return false;
      check_vector_bound(decl, node, out.vector, diagnostics);
      break;
    }
    case ParamKind::kNumber: {
      auto v = read_number(node, diagnostics);
      if (!v) return false;
      out.number = *v;
      if (!within_bound(*v, decl.bound)) {
        diagnostics.error(node.mark(), node.path(),
                          fmt::format("must be {}, found {}", bound_text(decl.bound), format_number(*v)));
      } else {
        check_range(decl, node, *v, diagnostics);
      }
      break;
    }
    case ParamKind::kInteger: {
      auto v = read_integer(node, diagnostics);
      if (!v) return false;
      out.integer = *v;
      if (!within_bound(static_cast<double>(*v), decl.bound)) {
        diagnostics.error(node.mark(), node.path(), fmt::format("must be {}, found {}", bound_text(decl.bound), *v));
      } else {
        check_range(decl, node, static_cast<double>(*v), diagnostics);
      }
      break;
    }
    case ParamKind::kBoolean: {
      auto v = read_bool(node, diagnostics);
      if (!v) return false;
      out.boolean = *v;
      break;
    }
    case ParamKind::kChoice: {
      auto v = read_string(node, diagnostics);
      if (!v) return false;
      if (std::find(decl.choices.begin(), decl.choices.end(), *v) == decl.choices.end()) {
        diagnostics.error(node.mark(), node.path(),
                          fmt::format("unknown value '{}'; valid values: {}", *v, join_names(decl.choices)));
        return false;
      }
      out.text = *v;
      break;
    }
    case ParamKind::kAxisVector: {
      if (node.is_sequence()) {
        if (static_cast<int>(node.size()) != axes) {
          diagnostics.error(
              node.mark(), node.path(),
              fmt::format("expected a number or a list of {} numbers (one per axis), found {}", axes, node.describe()));
          return false;
        }
        if (!read_number_list(node, axes, out.vector, diagnostics)) return false;
      } else {
        if (!node.is_scalar() || node.is_null()) {
          diagnostics.error(
              node.mark(), node.path(),
              fmt::format("expected a number or a list of {} numbers (one per axis), found {}", axes, node.describe()));
          return false;
        }
        auto v = read_number(node, diagnostics);
        if (!v) return false;
        out.vector = AxisVector::Constant(axes, *v);
      }
      check_vector_bound(decl, node, out.vector, diagnostics);
      break;
    }
    case ParamKind::kAxisMatrix: {
      const std::string expected =
          fmt::format("expected a number, a list of {0} numbers (diagonal) or a {0}x{0} list of lists", axes);
      bool full = false;
      if (node.is_sequence() && node.size() > 0 && node.at(0).is_sequence()) {
        full = true;
        if (static_cast<int>(node.size()) != axes) {
          diagnostics.error(node.mark(), node.path(), fmt::format("{}, found {} rows", expected, node.size()));
          return false;
        }
        out.matrix.resize(axes, axes);
        for (int r = 0; r < axes; ++r) {
          const ConfigNode row = node.at(static_cast<std::size_t>(r));
          if (!row.is_sequence() || static_cast<int>(row.size()) != axes) {
            diagnostics.error(row.mark(), row.path(), fmt::format("{}, found a row of {}", expected, row.describe()));
            return false;
          }
          AxisVector values;
          if (!read_number_list(row, axes, values, diagnostics)) return false;
          out.matrix.row(r) = values.transpose();
        }
      } else if (node.is_sequence()) {
        if (static_cast<int>(node.size()) != axes) {
          diagnostics.error(node.mark(), node.path(), fmt::format("{}, found {}", expected, node.describe()));
          return false;
        }
        AxisVector d;
        if (!read_number_list(node, axes, d, diagnostics)) return false;
        out.matrix = d.asDiagonal();
      } else {
        if (!node.is_scalar() || node.is_null()) {
          diagnostics.error(node.mark(), node.path(), fmt::format("{}, found {}", expected, node.describe()));
          return false;
        }
        auto v = read_number(node, diagnostics);
        if (!v) return false;
        out.matrix = AxisMatrix::Identity(axes, axes) * *v;
      }
      check_matrix_bound(decl, node, out.matrix, full, diagnostics);
      break;
    }
  }
  return diagnostics.size() == before;
}

void apply_default(const ParamDecl& decl, int axes, ParamValue& out) {
  if (std::holds_alternative<std::monostate>(decl.default_value)) return;
  out.present = true;
  if (const double* d = std::get_if<double>(&decl.default_value)) {
    out.number = *d;
    out.integer = static_cast<long>(*d);
    out.vector = AxisVector::Constant(axes, *d);
    out.matrix = AxisMatrix::Identity(axes, axes) * *d;
  } else if (const bool* b = std::get_if<bool>(&decl.default_value)) {
    out.boolean = *b;
  } else if (const std::string* s = std::get_if<std::string>(&decl.default_value)) {
    out.text = *s;
  }
  if (decl.kind == ParamKind::kFixedList && std::holds_alternative<double>(decl.default_value)) {
    out.vector = AxisVector::Constant(decl.size, std::get<double>(decl.default_value));
  }
}

}  // namespace

ParamDecl number_param(std::string name, std::string unit, std::string description) {
  return make(std::move(name), ParamKind::kNumber, std::move(unit), std::move(description));
}
ParamDecl axis_vector_param(std::string name, std::string unit, std::string description) {
  return make(std::move(name), ParamKind::kAxisVector, std::move(unit), std::move(description));
}
ParamDecl axis_matrix_param(std::string name, std::string unit, std::string description) {
  return make(std::move(name), ParamKind::kAxisMatrix, std::move(unit), std::move(description));
}
ParamDecl integer_param(std::string name, std::string description) {
  return make(std::move(name), ParamKind::kInteger, "", std::move(description));
}
ParamDecl bool_param(std::string name, std::string description) {
  return make(std::move(name), ParamKind::kBoolean, "", std::move(description));
}
ParamDecl choice_param(std::string name, std::vector<std::string> choices, std::string description) {
  ParamDecl d = make(std::move(name), ParamKind::kChoice, "", std::move(description));
  d.choices = std::move(choices);
  return d;
}
ParamDecl text_param(std::string name, std::string description) {
  return make(std::move(name), ParamKind::kText, "", std::move(description));
}
ParamDecl fixed_list_param(std::string name, int size, std::string unit, std::string description) {
  ParamDecl d = make(std::move(name), ParamKind::kFixedList, std::move(unit), std::move(description));
  d.size = size;
  return d;
}
ParamDecl custom_param(std::string name, std::string kind_text, std::string unit, std::string description) {
  ParamDecl d = make(std::move(name), ParamKind::kCustom, std::move(unit), std::move(description));
  d.kind_text = std::move(kind_text);
  return d;
}
ParamDecl in_range(ParamDecl decl, double min, double max) {
  decl.min = min;
  decl.max = max;
  return decl;
}
ParamDecl with_default_text(ParamDecl decl, std::string text) {
  decl.default_value = std::move(text);
  return decl;
}

std::vector<std::string> KeySection::names() const {
  std::vector<std::string> out;
  out.reserve(keys.size());
  for (const ParamDecl& k : keys) out.push_back(k.name);
  return out;
}

const ParamDecl& KeySection::key(std::string_view name) const {
  for (const ParamDecl& k : keys)
    if (k.name == name) return k;
  throw std::logic_error(fmt::format("key '{}' of '{}' was not declared", name, path));
}

ParamDecl with_default(ParamDecl decl, double value) {
  decl.default_value = value;
  return decl;
}
ParamDecl with_default(ParamDecl decl, bool value) {
  decl.default_value = value;
  return decl;
}
ParamDecl with_default(ParamDecl decl, std::string value) {
  decl.default_value = std::move(value);
  return decl;
}
ParamDecl required(ParamDecl decl) {
  decl.required = true;
  return decl;
}
ParamDecl positive(ParamDecl decl) {
  decl.bound = Bound::kPositive;
  return decl;
}
ParamDecl non_negative(ParamDecl decl) {
  decl.bound = Bound::kNonNegative;
  return decl;
}

const ParamValue* ParamValues::find(std::string_view name) const {
  for (const auto& v : values_) {
    if (v.decl && v.decl->name == name) return &v;
  }
  return nullptr;
}

const ParamValue& ParamValues::get(std::string_view name) const {
  const ParamValue* v = find(name);
  if (!v) throw std::logic_error(fmt::format("parameter '{}' was not declared", name));
  return *v;
}

bool ParamValues::has(std::string_view name) const {
  const ParamValue* v = find(name);
  return v && v->present;
}
bool ParamValues::given(std::string_view name) const {
  const ParamValue* v = find(name);
  return v && v->given;
}
double ParamValues::number(std::string_view name) const { return get(name).number; }
long ParamValues::integer(std::string_view name) const { return get(name).integer; }
bool ParamValues::boolean(std::string_view name) const { return get(name).boolean; }
const std::string& ParamValues::choice(std::string_view name) const { return get(name).text; }
const AxisVector& ParamValues::vector(std::string_view name) const { return get(name).vector; }
const AxisMatrix& ParamValues::matrix(std::string_view name) const { return get(name).matrix; }
const SourceMark& ParamValues::mark(std::string_view name) const { return get(name).mark; }
const std::string& ParamValues::path(std::string_view name) const { return get(name).path; }

ParamValues read_params(const std::vector<ParamDecl>& decls, MappingReader& reader, int axes,
                        Diagnostics& diagnostics) {
  std::vector<ParamValue> values;
  values.reserve(decls.size());
  for (const ParamDecl& decl : decls) {
    if (decl.kind == ParamKind::kCustom) {
      reader.allow(decl.name);  // a known key, left for its section's own code (a node type's factory)
      continue;
    }
    ParamValue v;
    v.decl = &decl;
    v.path = reader.node().child_path(decl.name);
    v.mark = reader.node().mark();
    auto node = reader.take(decl.name);
    if (node) {
      v.given = true;
      v.mark = node->mark();
      v.present = read_value(decl, *node, axes, v, diagnostics);
    } else if (decl.required) {
      if (reader.ok()) diagnostics.error(reader.node().mark(), v.path, "missing required key");
    } else {
      apply_default(decl, axes, v);
    }
    values.push_back(std::move(v));
  }
  return ParamValues(std::move(values));
}

std::string format_value(const ParamValue& value) {
  if (!value.present || !value.decl) return "none";
  switch (value.decl->kind) {
    case ParamKind::kNumber: return format_number(value.number);
    case ParamKind::kInteger: return fmt::format("{}", value.integer);
    case ParamKind::kBoolean: return value.boolean ? "true" : "false";
    case ParamKind::kChoice: return value.text;
    case ParamKind::kText: return value.text;
    case ParamKind::kFixedList: return format_vector(value.vector);
    case ParamKind::kCustom: return "";
    case ParamKind::kAxisVector: return format_vector(value.vector);
    case ParamKind::kAxisMatrix: return format_matrix(value.matrix);
  }
  return "";
}

std::string format_vector(const AxisVector& v) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v[i]);
  return s + "]";
}

std::string format_matrix(const AxisMatrix& m) {
  const bool diagonal = (m - AxisMatrix(m.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0;
  std::string s;
  if (diagonal) {
    s = "diag(";
    for (int i = 0; i < m.rows(); ++i) s += (i ? ", " : "") + format_number(m(i, i));
    return s + ")";
  }
  s = "[";
  for (int r = 0; r < m.rows(); ++r) {
    s += r ? ", [" : "[";
    for (int c = 0; c < m.cols(); ++c) s += (c ? ", " : "") + format_number(m(r, c));
    s += "]";
  }
  return s + "]";
}

std::string format_default(const ParamDecl& decl) {
  if (decl.required) return "required";
  if (const double* d = std::get_if<double>(&decl.default_value)) return format_number(*d);
  if (const bool* b = std::get_if<bool>(&decl.default_value)) return *b ? "true" : "false";
  if (const std::string* s = std::get_if<std::string>(&decl.default_value)) return *s;
  return "none";
}

std::string kind_name(const ParamDecl& decl) {
  if (!decl.kind_text.empty()) return decl.kind_text;
  if (decl.min || decl.max) {
    ParamDecl plain = decl;
    plain.min.reset();
    plain.max.reset();
    return fmt::format("{}, {} to {}", kind_name(plain), format_number(decl.min.value_or(-HUGE_VAL)),
                       format_number(decl.max.value_or(HUGE_VAL)));
  }
  switch (decl.kind) {
    case ParamKind::kText: return "text";
    case ParamKind::kFixedList: return fmt::format("list of {} numbers", decl.size);
    case ParamKind::kCustom: return "";
    case ParamKind::kNumber: return "number";
    case ParamKind::kAxisVector: return "per-axis vector";
    case ParamKind::kAxisMatrix: return "axis matrix";
    case ParamKind::kInteger: return "integer";
    case ParamKind::kBoolean: return "boolean";
    case ParamKind::kChoice: return "one of " + join_names(decl.choices);
  }
  return "";
}

}  // namespace mvdc
