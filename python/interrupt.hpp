// Long C++ work from Python with the GIL released and Ctrl-C honoured (docs/python.md#ctrl-c).
#pragma once

#include <atomic>
#include <functional>

namespace garst::python {

// Runs `work` on a worker thread with the GIL released. Every kSignalPoll the calling thread
// takes the GIL back briefly to run Python's signal handlers; when one raises (Ctrl-C's
// KeyboardInterrupt) it sets `stop`, which the work watches (SolveOptions::interrupt), waits for
// the work to return its best so far, and rethrows the Python exception. An exception of `work`
// is rethrown on the calling thread. Call with the GIL held.
void run_interruptible(const std::function<void()>& work, std::atomic<bool>& stop);

}  // namespace garst::python
