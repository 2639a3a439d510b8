#pragma once

#include <string>

namespace dve {

/// `text` as one POSIX shell word: in single quotes, each ' written as '\''.
inline std::string ShellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace dve
