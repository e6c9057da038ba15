#include "interrupt.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include <Python.h>
#include <pybind11/pybind11.h>

namespace garst::python {

namespace {
// How often a waiting call looks for a signal: Ctrl-C is honoured within about this much, plus
// the time the solver takes to notice the flag.
constexpr std::chrono::milliseconds kSignalPoll{50};
}  // namespace

void run_interruptible(const std::function<void()>& work, std::atomic<bool>& stop) {
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false, interrupted = false;

  PyThreadState* state = PyEval_SaveThread();  // the GIL released for the whole run
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    done = true;
    finished.notify_one();
  });
  std::unique_lock lock(mutex);
  while (!finished.wait_for(lock, kSignalPoll, [&] { return done; })) {
    if (interrupted) continue;  // already asked to stop: wait for the best so far
    lock.unlock();
    PyEval_RestoreThread(state);
    // Python runs signal handlers only on its main thread: this call is where they run.
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;
      stop = true;
    }
    state = PyEval_SaveThread();
    lock.lock();
  }
  lock.unlock();
  worker.join();
  PyEval_RestoreThread(state);

  if (interrupted) throw pybind11::error_already_set();  // the handler's exception, as raised
  if (error) std::rethrow_exception(error);
}

}  // namespace garst::python
