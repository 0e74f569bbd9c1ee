#pragma once
// SIGINT/SIGTERM without partial files. Outputs are written to a temporary file and renamed
// (io/atomic_file.hpp); a temporary file exists only while a write is in flight. Every write
// holds a WriteTicket; on a signal, a dedicated thread marks the run interrupted (no new file
// or write starts), waits until the writes in flight have finished (milliseconds: the
// encoding is done before), then re-raises the signal with its default action, so the
// process ends as killed by that signal with no temporary or half-written file left.
// SIGKILL cannot be caught: a write in flight then leaves its temporary file, under the
// writer's temporary name (never a final output name), and a final name is only ever a
// complete file because it appears by rename.

#include <memory>

namespace emotionize {

// Blocks SIGINT and SIGTERM in the calling thread (and so in every thread created after it)
// and starts the thread that handles them. Call once, from main, before starting workers.
// False when no thread could be started (a task limit): the signals then keep their default
// action (the process ends at once; a temporary named in that instant is removed by the next
// run, io/stale_temporaries.hpp).
bool installInterruptHandling();

// Call before returning the exit code: when SIGINT or SIGTERM arrived (or is pending), waits
// for the handler thread to end the process by that signal, so an interrupted run always ends
// as killed by it (a shell shows 130 for SIGINT, 143 for SIGTERM), never with a code of its own.
void endIfInterrupted();

// True once SIGINT or SIGTERM arrived (always false without installInterruptHandling()).
[[nodiscard]] bool interruptRequested();

// Permission to write one output; holding it keeps the process alive until the write ends.
class WriteTicket {
public:
  WriteTicket(); // blocks while an interrupt is being handled; use beginWrite()
  ~WriteTicket();
  WriteTicket(const WriteTicket&) = delete;
  WriteTicket& operator=(const WriteTicket&) = delete;
  WriteTicket(WriteTicket&&) = delete;
  WriteTicket& operator=(WriteTicket&&) = delete;
};

// A ticket, or null when the run was interrupted (then do not write).
[[nodiscard]] std::unique_ptr<WriteTicket> beginWrite();

} // namespace emotionize
