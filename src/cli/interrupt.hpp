// Ctrl-C (SIGINT) and SIGTERM during long work (docs/cli.md#interrupts): the first signal raises
// a flag that the solvers read wherever they read their clock, so the run stops as at its time
// limit and garst writes the best plan so far, marked "interrupted", then exits 130. A second
// signal ends garst at once (the default action); outputs are written atomically, so it never
// leaves a half-written file.
#pragma once

#include <atomic>

namespace garst::cli {

// Installs the handlers (once; later calls only return the flag) and returns the flag they
// raise, for SolveOptions::interrupt.
const std::atomic<bool>* catch_interrupts();

// Once the outputs of an interrupted run are written, the command throws garst::Interrupted
// (garst/util/error.hpp): main exits 130 (128 + SIGINT).

}  // namespace garst::cli
