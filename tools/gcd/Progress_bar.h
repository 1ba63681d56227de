// The progress of a run on stderr: a bar with the stage name and its fraction when stderr
// is a terminal, nothing when it is not (a log, a pipe, `gcd batch`'s children) or with
// --quiet. It also stops a run on SIGINT or SIGTERM, through the library's callback.

#ifndef GCD_TOOL_PROGRESS_BAR_H
#define GCD_TOOL_PROGRESS_BAR_H

#include <string>

namespace gcd_tool {

class Progress_bar
{
public:
  explicit Progress_bar(bool quiet);
  ~Progress_bar();
  Progress_bar(const Progress_bar&) = delete;
  Progress_bar& operator=(const Progress_bar&) = delete;

  void set_stage(const std::string& name);
  // the library's callback: false once an interrupt was received
  bool operator()(double fraction);
  // ends the bar's line, so that what follows starts on a fresh one
  void finish();
  // whether SIGINT or SIGTERM was received since they were caught
  static bool interrupted();
  // catches SIGINT and SIGTERM for interrupted(), as every bar does. Without
  // `restart_system_calls` they interrupt a blocking system call (`gcd batch`'s wait for
  // its children) instead of restarting it, so that the caller sees them at once.
  static void catch_interrupts(bool restart_system_calls);

private:
  void draw(double fraction);

  bool shown_;
  bool drawn_ = false;
  std::string stage_;
  double fraction_ = 0.;
  int last_percent_ = -1;
};

}  // namespace gcd_tool

#endif  // GCD_TOOL_PROGRESS_BAR_H
