#pragma once
// Running a shell command and reading what it prints: the revision of the tree (git), sbatch's job ids,
// the claims' registration history. One implementation for every caller.
#include <string>

namespace rgbd {

struct CommandOutput {
  int status = -1;  ///< the exit status; -1 when the command could not start or was killed
  std::string out;  ///< everything it printed on standard output
};

/// Runs `command` through /bin/sh and reads its standard output in full.
CommandOutput run_command(const std::string& command);

/// Single quotes for the shell.
std::string shell_quoted(const std::string& s);

}  // namespace rgbd
