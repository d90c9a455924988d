// The YAML reference (docs/yaml-reference.md), generated from the declarations: the graph file's
// keys (framework/graph_keys.h) and every registered type's parameters, then the sections a
// higher layer declares (the simulator's scenario file, scenario/scenario_keys.h), so that the
// framework never depends on them. `mvdc reference` prints the whole; a test keeps the committed
// file equal to it, and a framework test checks that the graph part is its beginning.
#pragma once

#include <string>
#include <vector>

#include "framework/param_decl.h"
#include "framework/registry.h"

namespace mvdc {

/// Sections of another file format, appended after the graph part.
struct ReferencePart {
  std::string title;  ///< "Scenario file"
  std::string intro;  ///< a paragraph
  std::vector<const KeySection*> sections;
};

/// The graph part: top-level keys, `safety:`, node types, virtual-force types.
std::string yaml_reference_markdown(const Registry& registry);
/// The graph part followed by `more`.
std::string yaml_reference_markdown(const Registry& registry, const std::vector<ReferencePart>& more);
/// One section: "### `PATH`", its description and its table of keys.
std::string key_section_markdown(const KeySection& section);

}  // namespace mvdc
