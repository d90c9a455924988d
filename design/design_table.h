// DIR/candidates.csv of `mvdc design` (docs/design.md): one row per grid point, in point order —
// point, the parameters, stage, the analysis values, the summary metrics, objective,
// nominal.<k>, samples, then per requirement k passed.<k>, rate.<k>, wilson_low.<k>,
// wilson_high.<k>, and failed_requirement (k, from 1), note. Numbers as summary.csv prints them;
// an empty field has no value. A shard writes its rows (shard 1 with the header), so the shards'
// tables in order are the whole one; the design is finished from the table alone.
#pragma once

#include <string>
#include <vector>

#include "design/design_spec.h"
#include "design/design_study.h"

namespace mvdc::design {

/// The column names, in order (a parameter by its name, unquoted).
std::vector<std::string> candidates_columns(const DesignSpec& spec);
/// The header line (with its newline).
std::string candidates_header(const DesignSpec& spec);
/// The rows of `candidates` (and the header first when `header`).
std::string candidates_csv(const DesignSpec& spec, const std::vector<Candidate>& candidates, bool header);
/// The rows of a whole table (its header included) back, checked against the spec's columns.
/// Throws ConfigError located at `file`:LINE for a row or header that does not fit.
std::vector<Candidate> parse_candidates_csv(const DesignSpec& spec, const std::string& text, const std::string& file);

}  // namespace mvdc::design
