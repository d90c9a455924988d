#include "design/design_grid.h"

#include <fmt/format.h>

#include "framework/diagnostics.h"

namespace mvdc::design {

std::vector<std::string> DesignGrid::at(long point) const {
  std::vector<std::string> out(axes.size());
  for (std::size_t p = axes.size(); p-- > 0;) {
    const long count = static_cast<long>(axes[p].size());
    out[p] = axes[p][static_cast<std::size_t>(point % count)];
    point /= count;
  }
  return out;
}

DesignGrid design_grid(const DesignSpec& spec) {
  DesignGrid grid;
  double size = 1.0;
  std::string shape;
  for (const DesignParameter& p : spec.parameters) {
    grid.axes.push_back(p.values());
    size *= static_cast<double>(grid.axes.back().size());
    shape += fmt::format("{}{} {}", shape.empty() ? "" : " x ", grid.axes.back().size(), p.name);
  }
  if (size > static_cast<double>(kMaxDesignPoints)) {
    const SourceMark mark = spec.parameters.empty() ? SourceMark{} : spec.parameters.front().mark;
    throw ConfigError({Diagnostic{mark, "parameters",
                                  fmt::format("{} = {:.4g} points; a design has at most {} (fewer levels, or fix a "
                                              "parameter with `set:`)",
                                              shape, size, kMaxDesignPoints)}});
  }
  grid.size = spec.parameters.empty() ? 0 : static_cast<long>(size);
  return grid;
}

}  // namespace mvdc::design
