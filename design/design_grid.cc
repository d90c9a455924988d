#include "design/design_grid.h"

#include <fmt/format.h>

#include "framework/diagnostics.h"

namespace mvdc::design {

std::vector<std::string> DesignGrid::at(long point) const {
  const std::vector<long> levels = points.at(point);
  std::vector<std::string> out(axes.size());
  for (std::size_t p = 0; p < axes.size(); ++p) out[p] = axes[p][static_cast<std::size_t>(levels[p])];
  return out;
}

DesignGrid design_grid(const DesignSpec& spec) {
  DesignGrid grid;
  std::vector<long> sizes;
  std::string shape;
  for (const DesignParameter& p : spec.parameters) {
    grid.axes.push_back(p.values());
    sizes.push_back(static_cast<long>(grid.axes.back().size()));
    shape += fmt::format("{}{} {}", shape.empty() ? "" : " x ", grid.axes.back().size(), p.name);
  }
  try {
    grid.points = studies::Grid(sizes, kMaxDesignPoints);
  } catch (const studies::GridTooLarge& e) {
    const SourceMark mark = spec.parameters.empty() ? SourceMark{} : spec.parameters.front().mark;
    throw ConfigError({Diagnostic{mark, "parameters",
                                  fmt::format("{} = {:.4g} points; a design has at most {} (fewer levels, or fix a "
                                              "parameter with `set:`)",
                                              shape, e.points(), kMaxDesignPoints)}});
  }
  grid.size = spec.parameters.empty() ? 0 : grid.points.size();
  return grid;
}

}  // namespace mvdc::design
