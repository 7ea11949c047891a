#include "measure/reference_header.hpp"

#include <fstream>
#include <stdexcept>

namespace flotsam {

std::string reference_header(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open reference data " + path);
  std::string header;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '#') header += line.substr(1) + ' ';
  return std::regex_replace(header, std::regex(R"(\s+)"), " ");
}

std::smatch header_match(const std::string& header, const std::string& pattern, const std::string& what,
                         const std::string& path) {
  std::smatch m;
  if (!std::regex_search(header, m, std::regex(pattern)))
    throw std::runtime_error(path + ": the header does not state " + what);
  return m;
}

double header_number(const std::string& text) {
  std::string digits;
  for (char c : text)
    if (c != ',') digits += c;
  return std::stod(digits);
}

}  // namespace flotsam
