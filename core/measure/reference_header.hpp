// The '#' header of a reference data file (tests/validation/refdata), read
// for the figures its prose states: DualSPHysics's spacing, steps, wall
// times and memory in dualsphysics_dambreak3d.txt and
// dualsphysics_dambreak_front.txt.
#pragma once

#include <regex>
#include <string>

namespace flotsam {

// The '#' lines of `path` joined, one space between words (across lines).
// Throws std::runtime_error when the file cannot be opened.
std::string reference_header(const std::string& path);

// The first match of `pattern` in the header, or std::runtime_error naming
// the file and `what` it does not state. The match points into `header`.
std::smatch header_match(const std::string& header, const std::string& pattern, const std::string& what,
                         const std::string& path);

// A number as the header writes it, thousands with commas: "15,880" -> 15880.
double header_number(const std::string& text);

}  // namespace flotsam
