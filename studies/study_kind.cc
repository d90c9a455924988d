#include "studies/study_kind.h"

namespace mvdc::sim {

const StudyKind* find_study_kind(const StudyKinds& kinds, const std::string& name) {
  for (const StudyKind* kind : kinds)
    if (kind->name == name) return kind;
  return nullptr;
}

std::string study_kind_choices(const StudyKinds& kinds) {
  std::string out;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    out += (i == 0 ? "" : i + 1 == kinds.size() ? " or " : ", ") + kinds[i]->name;
  return out;
}

}  // namespace mvdc::sim
