// cpm-core (private): helpers for the by-name factories.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace cpm::detail {

std::string lowercase(std::string s);
// "cpm: unknown <what> 'name' (valid: a, b, c)"
std::invalid_argument unknownName(const std::string& what, const std::string& name,
                                  const std::vector<std::string>& valid);
// Position of lowercase(name) in valid (lowercase names); throws unknownName otherwise.
int nameIndex(const std::string& what, const std::string& name, const std::vector<std::string>& valid);

}  // namespace cpm::detail
