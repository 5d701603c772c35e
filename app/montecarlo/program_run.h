// runs a short-lived program (sbatch, scontrol, ...) to its end and keeps what it printed
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace lander::montecarlo {

struct ProgramResult {
  int exit_code = -1;  // the exit status; 128 + N for signal N; 127 when it could not be started
  std::string out;     // what it wrote to stdout
  std::string err;     // what it wrote to stderr

  bool ok() const { return exit_code == 0; }
  std::string LastErrorLine() const;  // the last non-empty line of err (else of out), trimmed
};

// runs args[0] (looked up on PATH) with args, stdin from /dev/null, and waits for it
ProgramResult RunProgram(const std::vector<std::string>& args);

// the full path of an executable name on PATH; nullopt when there is none
std::optional<std::string> FindOnPath(const std::string& name);

}  // namespace lander::montecarlo
