#pragma once
// Errors that name the input at fault. The runner catches them per frame / pair / run, records the
// message in the results and carries on with the rest of the experiment.
#include <stdexcept>
#include <string>

namespace rgbd {

/// A file or folder that is missing, unreadable, malformed or inconsistent. The message names it.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// An experiment config or method parameter that is unknown or of the wrong type.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A library's exception text as one plain line for a results table: terminal colour codes (Open3D
/// colours its errors) and line breaks removed.
inline std::string plain_message(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\x1b' && i + 1 < text.size() && text[i + 1] == '[') {
      i += 2;
      while (i < text.size() && !(text[i] >= '@' && text[i] <= '~')) ++i;  // up to the final byte
      continue;
    }
    out += (text[i] == '\n' || text[i] == '\r') ? ' ' : text[i];
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace rgbd
