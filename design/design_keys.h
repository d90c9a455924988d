// The declared keys of a design spec (`mvdc design SPEC`, design/design_spec.h): the reader
// (design_spec.cc) binds to them (MappingReader::declare_keys) and `mvdc reference` prints them
// after the scenario part (framework/reference_doc.h).
#pragma once

#include <vector>

#include "framework/param_decl.h"
#include "framework/reference_doc.h"

namespace mvdc::design::design_keys {

const KeySection& top_level();
const KeySection& parameter();    ///< parameters.NAME
const KeySection& condition();    ///< conditions.NAME
const KeySection& requirement();  ///< requirements[i]
const KeySection& objective();
const KeySection& certify();
const KeySection& compare();

/// Every section above, in reference order.
std::vector<const KeySection*> all();
/// The design-spec part of the reference.
ReferencePart reference_part();

}  // namespace mvdc::design::design_keys
