// wmr-asmc -- a file written so that its path never holds a partial file.
//
// AtomicOutput writes data to a hidden temporary file in the target's
// directory (`<dir>/.<basename>.tmp.XXXXXX`), and only commit() renames it
// over the target (rename(2) within one directory is atomic).  Until commit()
// succeeds an existing target keeps its old content; a missing target stays
// missing.  The temporary file is registered for removal on every terminating
// signal (cleanup.hpp); after SIGKILL or a power loss it may remain, but the
// target is never partial.
//
// Which file is written (README, "Output files"):
//   * a symbolic link is followed to the file it names in the end (realpath):
//     the temporary is created beside that file and renamed over it, so the
//     link stays a link; a link to nothing is refused;
//   * an existing character device or FIFO (a terminal, /dev/null, a pipe,
//     /dev/stdout of a pipe) is written directly: no temporary, no rename,
//     so it is never replaced (and is not atomic); a FIFO nobody reads is
//     refused at once instead of blocking;
//   * a socket, a block device or a directory is refused, and so is a new file
//     in /dev, /proc or /sys (nothing is ever renamed into them);
//   * an existing write-protected file is refused unless OpenOptions::force.
//
// POSIX/Linux only.  An AtomicOutput object is not thread-safe; different
// objects may be used from different threads.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wmr/io/error.hpp"

struct stat;

namespace wmr::io {

/// True once any AtomicOutput's write failed (ENOSPC, EFBIG, EIO, EPIPE, ...)
/// in this process: a run polls it to stop at the first failed write instead
/// of computing on for nothing. Async-signal-safe, thread-safe.
bool any_write_failed() noexcept;
void clear_write_failed() noexcept;  ///< for tests
/// The first failed write's message, "cannot write '<file>': write failed:
/// <reason>", or empty.
std::string first_write_failure();

/// `a` and `b` exist and are the same regular file (device and inode), e.g.
/// an output that is also an input.
bool same_file(const std::string& a, const std::string& b) noexcept;

struct OpenOptions {
  bool force = false;  ///< replace an existing write-protected file (--force)
  /// fsync the file before the rename and its directory after (--fsync). Off:
  /// write-then-rename still never leaves a partial file at the target, but
  /// after a power loss or kernel crash the target may hold the old file or
  /// a new one whose data had not reached the disk (empty or truncated).
  bool fsync = false;
  /// Files (device, inode) this output must never replace: the run's inputs
  /// (file_claims.hpp, FileClaims::input_ids). Checked again at commit(), just
  /// before the rename: an input that has come to stand at the output's name
  /// since open() (a link swapped, a file moved there) is refused, not replaced.
  std::vector<std::pair<unsigned long long, unsigned long long>> keep;
};

class AtomicOutput {
 public:
  static constexpr std::size_t kBufferSize = 64 * 1024;

  AtomicOutput() noexcept = default;
  ~AtomicOutput();  // abort() unless committed
  AtomicOutput(AtomicOutput&& other) noexcept;
  AtomicOutput& operator=(AtomicOutput&& other) noexcept;  // aborts *this first
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  // target == "-": write to stdout directly (no temp file, no atomicity;
  // commit() only flushes).  Otherwise create the temp file next to target.
  // On failure the Error is one line such as
  //   cannot write 'out/x.csv': directory 'out' does not exist
  //   cannot write 'out/x.csv': directory 'out' is not writable: Permission denied
  // If *this was already open, the previous output is aborted first.
  Error open(const std::string& target);
  Error open(const std::string& target, const OpenOptions& options);

  // Buffered write.  Returns false if this or any earlier write failed (the
  // first error is kept and reported by commit()) or if not open.  A bool,
  // not an Error: it runs per row, and the message is built once, by commit().
  bool write(const char* data, std::size_t n);
  bool write(std::string_view s) { return write(s.data(), s.size()); }

  // flush, fsync (only with OpenOptions::fsync), close, rename(temp, target)
  // (then, with fsync, a best-effort fsync of the directory).  On any failure the temp file is removed and the Error is
  // one readable line; the target is left untouched.
  Error commit();

  // Discard everything: close and unlink the temp file (target untouched).
  // Safe to call at any time, also after commit (then it does nothing).
  void abort() noexcept;

  bool is_open() const noexcept { return fd_ >= 0; }
  bool committed() const noexcept { return committed_; }
  bool good() const noexcept { return error_ == 0; }  // no write error so far
  int error_code() const noexcept { return error_; }  // first errno, 0 if none
  bool is_stdout() const noexcept { return to_stdout_; }
  bool is_direct() const noexcept { return direct_; }  // a device or FIFO, written in place
  const std::string& target() const noexcept { return target_; }
  // Path of the hidden temp file while open; empty for stdout, after
  // commit() and after abort().
  const std::string& temp_path() const noexcept { return temp_path_; }

 private:
  Error open_direct(const std::string& path, const struct stat& st);
  bool flush_buffer() noexcept;
  bool write_all(const char* p, std::size_t n) noexcept;
  void take(AtomicOutput& other) noexcept;

  int fd_ = -1;
  int slot_ = -1;  // index in the signal-cleanup registry, -1 if none
  int error_ = 0;  // first errno of a failed write
  bool to_stdout_ = false;
  bool direct_ = false;  // a device or FIFO written in place
  bool committed_ = false;
  bool fsync_ = false;  // OpenOptions::fsync
  std::string target_;
  std::string dir_;
  std::string temp_path_;
  std::string final_path_;  // the file renamed over: target_ with links resolved
  bool via_link_ = false;   // target_ was a symbolic link at open(): it must still name final_path_
  std::vector<std::pair<unsigned long long, unsigned long long>> keep_;  // OpenOptions::keep
  std::unique_ptr<char[]> buf_;
  std::size_t len_ = 0;
};

}  // namespace wmr::io
