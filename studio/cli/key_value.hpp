// The check of a KEY=VALUE option (--set, --view): text before an '=' that
// is not empty. Plain CLI11, no case loading (the loader checks the key).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace flotsam::cli {

// `expected` names the form in the message: "expected KEY=VALUE, got 'x'"
inline CLI::Validator key_value_validator(const std::string& expected = "KEY=VALUE") {
  return CLI::Validator(
      [expected](std::string& v) -> std::string {
        const auto eq = v.find('=');
        if (eq == std::string::npos || eq == 0) return "expected " + expected + ", got '" + v + "'";
        return {};
      },
      "KEY=VALUE");
}

}  // namespace flotsam::cli
