// Runs this program again in a fresh process, as the data-set runners do for each
// measurement: its peak memory is its own, its result does not depend on what ran before
// it in the runner, and a crash or hang stops only that measurement.

#ifndef GCD_BENCHMARK_CHILD_PROCESS_H
#define GCD_BENCHMARK_CHILD_PROCESS_H

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace Child_process {

struct Result
{
  bool ok = false;        // exited with status 0
  double peak_mib = 0.;   // the child's peak resident memory (wait4)
};

// Runs /proc/self/exe as `program_name arguments...`, killed by SIGALRM after
// `seconds_allowed` (the alarm is kept across exec), and waits for it.
inline Result run_this_program(const std::string& program_name, const std::vector<std::string>& arguments,
                               unsigned int seconds_allowed)
{
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program_name.c_str()));
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    alarm(seconds_allowed);
    execv("/proc/self/exe", argv.data());
    std::_Exit(127);
  }
  Result result;
  int status = 0;
  struct rusage usage {};
  if (pid < 0 || wait4(pid, &status, 0, &usage) < 0) return result;
  result.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  result.peak_mib = double(usage.ru_maxrss) / 1024.;
  return result;
}

}  // namespace Child_process

#endif  // GCD_BENCHMARK_CHILD_PROCESS_H
