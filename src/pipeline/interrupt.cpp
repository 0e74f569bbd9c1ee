#include "pipeline/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <shared_mutex>
#include <system_error>
#include <thread>

#include <unistd.h>

#include <pthread.h>

namespace emotionize {
namespace {

std::atomic<bool> g_interrupted{false};
// Writers hold it shared; the signal thread takes it exclusively before ending the process.
std::shared_mutex g_writes;

sigset_t interruptSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

void handleInterrupts() {
  const sigset_t set = interruptSignals();
  int signal = 0;
  if (sigwait(&set, &signal) != 0) {
    return;
  }
  g_interrupted = true;
  g_writes.lock(); // never released: the process ends below
  std::signal(signal, SIG_DFL);
  sigset_t one;
  sigemptyset(&one);
  sigaddset(&one, signal);
  pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
  std::raise(signal);
}

} // namespace

bool installInterruptHandling() {
  const sigset_t set = interruptSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  try {
    std::thread(handleInterrupts).detach();
  } catch (const std::system_error&) { // no thread to spare (a task limit): default actions
    pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    return false;
  }
  return true;
}

void endIfInterrupted() {
  sigset_t pending;
  sigemptyset(&pending);
  sigpending(&pending);
  if (!g_interrupted && sigismember(&pending, SIGINT) == 0 && sigismember(&pending, SIGTERM) == 0) {
    return;
  }
  for (;;) { // the handler thread ends the process once the writes in flight are done
    pause();
  }
}

bool interruptRequested() {
  return g_interrupted;
}

WriteTicket::WriteTicket() {
  g_writes.lock_shared();
}
WriteTicket::~WriteTicket() {
  g_writes.unlock_shared();
}

std::unique_ptr<WriteTicket> beginWrite() {
  if (g_interrupted) {
    return nullptr;
  }
  auto ticket = std::make_unique<WriteTicket>();
  // The signal may have arrived while this thread waited for the lock.
  if (g_interrupted) {
    return nullptr;
  }
  return ticket;
}

} // namespace emotionize
