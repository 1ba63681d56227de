// The callback a run gets from Python: it takes the GIL back for a moment on each call
// (the run itself holds no GIL), lets Python handle pending signals, so that Ctrl-C stops
// the run, and asks the user's progress callable whether to go on.

#ifndef GCD_PYTHON_RUN_CONTROL_H
#define GCD_PYTHON_RUN_CONTROL_H

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <stdexcept>

namespace gcd_python {

namespace py = pybind11;

// raised in Python as cgal_gcd.Cancelled when the progress callable returned False
struct Cancelled : std::runtime_error
{
  Cancelled() : std::runtime_error("the progress callable returned False: the run was stopped") {}
};

// what `work` returns, run without the GIL, so that other Python threads go on meanwhile
template <class Work>
auto without_gil(Work&& work)
{
  py::gil_scoped_release release;
  return work();
}

class Run_control
{
public:
  // `progress`: None, or a callable taking the fraction done; `threads`: None for every
  // core, else at least 1
  Run_control(py::object progress, const py::object& threads);
  Run_control(const Run_control&) = delete;
  Run_control& operator=(const Run_control&) = delete;

  // true to go on; called by the run, on the thread that called the binding, without the GIL
  bool operator()(double fraction);

  bool sequential() const { return threads_ == 1; }

  // after the run, with the GIL: raises what stopped it, if anything did (the callable's
  // exception, KeyboardInterrupt from a signal, or Cancelled)
  void raise_if_stopped();

private:
  py::object progress_;
  std::size_t threads_ = 0;  // 0: every core
  std::shared_ptr<void> thread_limit_;  // a tbb::global_control while `threads_` > 1
  std::optional<py::error_already_set> error_;
  bool cancelled_ = false;
};

}  // namespace gcd_python

#endif  // GCD_PYTHON_RUN_CONTROL_H
