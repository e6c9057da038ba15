#include "interrupt.hpp"

#include <csignal>

namespace garst::cli {

namespace {

std::atomic<bool> interrupt_raised{false};
static_assert(std::atomic<bool>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

extern "C" void raise_interrupt(int) { interrupt_raised.store(true, std::memory_order_relaxed); }

void install(int signal) {
  struct sigaction action {};
  action.sa_handler = raise_interrupt;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the handler runs once, so a second Ctrl-C ends garst at once.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(signal, &action, nullptr);
}

}  // namespace

const std::atomic<bool>* catch_interrupts() {
  static const bool installed = [] {
    install(SIGINT);
    install(SIGTERM);
    return true;
  }();
  (void)installed;
  return &interrupt_raised;
}

}  // namespace garst::cli
