// Runs the built `hriprox` command line for the CLI tests: exit status and everything it
// printed (standard output and error together).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace hriprox::testing {

inline const std::string kHriproxBinary = std::string(HRIPROX_BINARY_DIR) + "/tools/hriprox";

struct CommandRun {
  int status = -1;     // exit status, -1 when the command did not exit normally
  std::string output;  // standard output and standard error
};

// `args` is appended to the binary's path as shell words (quote paths yourself).
inline CommandRun runHriprox(const std::string& args) {
  CommandRun r;
  FILE* pipe = popen(("'" + kHriproxBinary + "' " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace hriprox::testing
