// The trace CSV format written by mvdc (trace.csv, the Recorder's log): a header line of the column
// names joined by ',', then one line per row, each number the shortest text that reads back to the
// same double ("{}" in fmt: Dragonbox), "inf", "-inf", "nan". One helper for every writer of the
// format, so that they all write the same bytes for the same rows.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mvdc {

/// Room for one value: its text is at most 24 characters (sign, 17 digits, point, "e-308").
inline constexpr std::size_t kMaxCsvNumberChars = 32;

/// Writes `value` at `out` (room for kMaxCsvNumberChars) and returns one past its last character.
/// No allocation, no locale.
char* write_csv_number(char* out, double value);

/// The header line: the names joined by ',', then '\n'.
std::string csv_header(const std::vector<std::string>& columns);

}  // namespace mvdc
