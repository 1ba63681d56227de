#include "Progress_bar.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>

namespace gcd_tool {

namespace {

volatile std::sig_atomic_t interrupt_received = 0;

extern "C" void on_interrupt(int) { interrupt_received = 1; }

}  // namespace

Progress_bar::Progress_bar(bool quiet) : shown_(!quiet && isatty(STDERR_FILENO) == 1)
{
  // The library polls the callback every 0.1 s or so, so a run stops soon after Ctrl-C
  // with its files untouched, where the default action would kill it mid-write.
  catch_interrupts(true);
}

Progress_bar::~Progress_bar() { finish(); }

void Progress_bar::set_stage(const std::string& name)
{
  stage_ = name;
  last_percent_ = -1;
  draw(fraction_);
}

bool Progress_bar::operator()(double fraction)
{
  fraction_ = std::max(fraction_, fraction);
  draw(fraction_);
  return interrupt_received == 0;
}

void Progress_bar::finish()
{
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

bool Progress_bar::interrupted() { return interrupt_received != 0; }

void Progress_bar::catch_interrupts(bool restart_system_calls)
{
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = restart_system_calls ? SA_RESTART : 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void Progress_bar::draw(double fraction)
{
  if (!shown_) return;
  const int percent = int(100. * fraction);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int width = 30;
  const int filled = std::clamp(int(width * fraction), 0, width);
  std::fprintf(stderr, "\r%-22s [%.*s%*s] %3d%%", stage_.c_str(), filled, "##############################",
               width - filled, "", percent);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace gcd_tool
