#pragma once
/// Runs another program (the Slurm commands) without a shell: no quoting of its arguments,
/// its output captured.
#include <string>
#include <vector>

namespace fp::cli {

struct ProgramResult {
  bool found = true;  ///< false: no such program on PATH
  int status = -1;    ///< exit status (128 + signal if it was killed)
  std::string output; ///< what it wrote, stdout and stderr together
};

/// Runs argv[0] (looked up on PATH) with the arguments argv[1..] and waits for it.
ProgramResult run_program(const std::vector<std::string>& argv);

/// Whether a program is on PATH (an executable file in one of its directories).
bool on_path(const std::string& program);

}  // namespace fp::cli
