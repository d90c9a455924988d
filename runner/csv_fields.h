// The fields of one line of a CSV log (mvdc replay, identify-tool, check-signs): comma-separated,
// blanks around a field ignored, numbers as trace.csv prints them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mvdc::sim {

/// `s` without leading and trailing blanks (spaces, tabs, a carriage return).
std::string_view trim_field(std::string_view s);
/// The trimmed fields of `line`, split at every comma.
std::vector<std::string_view> split_fields(std::string_view line);
/// A number as trace.csv prints it (and as a hand-written log may: a leading '+'); inf and nan too.
/// False when `field` is not one whole number.
bool parse_number(std::string_view field, double& out);
/// The lines of the log file `path`, as views into `text` (which receives the file's bytes, a
/// UTF-8 byte order mark dropped): split at '\n', a final newline ends the last row rather than
/// starting an empty one. Throws LogError "PATH: error: cannot open file".
std::vector<std::string_view> read_log_lines(const std::string& path, std::string& text);

}  // namespace mvdc::sim
