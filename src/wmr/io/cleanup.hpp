// wmr-asmc -- removing temporary files when the program is stopped by a signal.
//
// install_cleanup_on_signals() installs handlers for every terminating signal
// (SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE,
// SIGXFSZ, SIGVTALRM, SIGPROF, SIGXCPU) that unlink every temporary file
// registered here (AtomicOutput registers its own).
//   * SIGINT : temp files are removed and interrupted() becomes true; the
//              program keeps running so its loop can poll interrupted(),
//              print a message and exit non-zero.  commit() of an output
//              whose temp file was removed fails ("interrupted ...").
//              A second SIGINT terminates the process with the default action.
//   * the others: temp files are removed, then the signal is re-raised with
//              the default action (the process terminates as usual, and its
//              exit status says the signal).
//   * SIGXFSZ raised by the kernel for the process's own write beyond
//              `ulimit -f` is not fatal: that write fails with EFBIG, which
//              the program reports (a failed write) after removing its
//              temporary. SIGXFSZ sent by another process terminates.
//   * SIGKILL (and power loss, etc.) cannot be caught: a temporary file may
//     remain in its directory.
// Signals that are ignored (SIG_IGN, e.g. background jobs / nohup) when
// install_cleanup_on_signals() is called stay ignored.
//
// POSIX/Linux only.
#pragma once

#include <string>

namespace wmr::io {

// Any of the standard descriptors 0, 1, 2 that is closed (`2>&-`) gets
// /dev/null opened on it, so that no file the program opens later (a
// temporary output) becomes fd 1 or 2 and receives warnings or progress
// lines. Call first thing in main(). False if /dev/null cannot be opened (the
// program should then exit: it cannot even report).
bool open_standard_fds() noexcept;

/// Standard output was closed when open_standard_fds() ran: `-o -` is refused
/// (atomic_output.hpp) instead of writing the CSV into /dev/null.
bool stdout_was_closed() noexcept;

/// At the end of main(): what the program printed on standard output (help,
/// --version, --dry-run, a summary) reached it. False, with a reason, after a
/// failed write or flush (`> /dev/full`, a closed pipe) or when standard
/// output was closed and something was printed.
bool stdout_delivered(std::string& reason) noexcept;

/// Around creating and registering a temporary file (atomic_output.cpp):
/// begin returns false once a terminating signal is being handled (create
/// nothing then); end after register_temp_file(). The handler waits for every
/// creation begun to end before its last pass, so none is left behind.
bool begin_temp_creation() noexcept;
void end_temp_creation() noexcept;

// Install the cleanup handlers described above.  Call once,
// early in main(); calling again re-installs them.
void install_cleanup_on_signals() noexcept;
// True once a SIGINT was received by the handler.  Async-signal-safe.
bool interrupted() noexcept;
// Reset the flag (mainly for tests).
void clear_interrupted() noexcept;

// The registry: no fixed number of slots (chunks of doubling size, allocated
// by register_temp_file() outside signal context and never moved or freed, so
// the handler needs no allocation or lock).  register_temp_file() returns the
// slot, or -1 when the path is too long (>= 4096 bytes) or no memory is left
// (the file then just has no signal cleanup).  Thread-safe.  A slot of -1 is
// accepted, and ignored, by the others.
int register_temp_file(const std::string& path) noexcept;
void unregister_temp_file(int slot) noexcept;
// True when the handler has unlinked the file of `slot`.
bool temp_file_removed_by_signal(int slot) noexcept;
// Number of registered (active) temporary files, for tests.
int registered_temp_files() noexcept;

}  // namespace wmr::io
