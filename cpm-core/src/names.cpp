// cpm-core: helpers for the by-name factories (stress models, drag laws, limiters).
#include "names.hpp"

#include <algorithm>
#include <cctype>

namespace cpm::detail {

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s;
}

std::invalid_argument unknownName(const std::string& what, const std::string& name,
                                  const std::vector<std::string>& valid) {
  std::string list;
  for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
  return std::invalid_argument("cpm: unknown " + what + " '" + name + "' (valid: " + list + ")");
}

int nameIndex(const std::string& what, const std::string& name, const std::vector<std::string>& valid) {
  const auto it = std::find(valid.begin(), valid.end(), lowercase(name));
  if (it == valid.end()) throw unknownName(what, name, valid);
  return static_cast<int>(it - valid.begin());
}

}  // namespace cpm::detail
