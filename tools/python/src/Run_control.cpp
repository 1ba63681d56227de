#include "Run_control.h"

#include <utility>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace gcd_python {

Run_control::Run_control(py::object progress, const py::object& threads) : progress_(std::move(progress))
{
  if (!progress_.is_none() && !PyCallable_Check(progress_.ptr()))
    throw py::type_error("progress must be None or a callable taking the fraction done");
  if (!threads.is_none()) {
    // a bool is an int in Python, and threads=True is a mistake
    if (py::isinstance<py::bool_>(threads) || !py::isinstance<py::int_>(threads))
      throw py::type_error("threads must be None or an int");
    const long long count = threads.cast<long long>();
    if (count < 1) throw py::value_error("threads must be at least 1, or None for every core");
    threads_ = std::size_t(count);
  }
#ifdef CGAL_LINKED_WITH_TBB
  if (threads_ > 1)
    thread_limit_ = std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads_);
#endif
}

bool Run_control::operator()(double fraction)
{
  py::gil_scoped_acquire gil;
  if (error_ || cancelled_) return false;
  // Python runs its signal handlers here, on the main thread: SIGINT's raises KeyboardInterrupt
  if (PyErr_CheckSignals() != 0) {
    error_.emplace();
    return false;
  }
  if (progress_.is_none()) return true;
  try {
    const py::object answer = progress_(fraction);
    // the library ignores what the last call (1, once the output is written) returns
    if (answer.ptr() == Py_False && fraction < 1.) {
      cancelled_ = true;
      return false;
    }
  } catch (py::error_already_set& error) {
    error_.emplace(std::move(error));
    return false;
  }
  return true;
}

void Run_control::raise_if_stopped()
{
  if (error_) {
    py::error_already_set error = std::move(*error_);
    error_.reset();
    throw error;
  }
  if (cancelled_) throw Cancelled();
}

}  // namespace gcd_python
