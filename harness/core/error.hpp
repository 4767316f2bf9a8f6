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

}  // namespace rgbd
