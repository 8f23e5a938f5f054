// wmr-asmc -- a file written so that its path never holds a partial file
// (see atomic_output.hpp).

#include "wmr/io/atomic_output.hpp"

#include "wmr/io/cleanup.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace wmr::io {

// ---------------------------------------------------------------------------
// AtomicOutput
// ---------------------------------------------------------------------------

namespace {

std::string errstr(int e) { return std::generic_category().message(e); }

std::atomic<bool> g_write_failed{false};
std::mutex g_failure_mu;
std::string g_first_failure;  // under g_failure_mu

void note_write_failure(const std::string& target, int e) noexcept {
  g_write_failed.store(true, std::memory_order_relaxed);
  try {
    std::lock_guard<std::mutex> lock(g_failure_mu);
    if (g_first_failure.empty()) g_first_failure = "cannot write '" + target + "': write failed: " + errstr(e);
  } catch (...) {
  }
}

// Current umask without changing it process-wide (umask(2) can only be read
// by setting it, which races with other threads creating files).
mode_t current_umask() {
  int fd = ::open("/proc/self/status", O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    char buf[2048];
    std::size_t len = 0;
    while (len < sizeof buf - 1) {
      ssize_t r = ::read(fd, buf + len, sizeof buf - 1 - len);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) break;
      len += static_cast<std::size_t>(r);
    }
    ::close(fd);
    buf[len] = '\0';
    if (const char* p = std::strstr(buf, "\nUmask:")) {
      char* end = nullptr;
      long m = std::strtol(p + 7, &end, 8);
      if (end != p + 7 && m >= 0 && m <= 0777) return static_cast<mode_t>(m);
    }
  }
  mode_t m = ::umask(022);
  ::umask(m);
  return m;
}

}  // namespace

AtomicOutput::~AtomicOutput() { abort(); }

AtomicOutput::AtomicOutput(AtomicOutput&& other) noexcept { take(other); }

AtomicOutput& AtomicOutput::operator=(AtomicOutput&& other) noexcept {
  if (this != &other) {
    abort();
    take(other);
  }
  return *this;
}

void AtomicOutput::take(AtomicOutput& o) noexcept {
  fd_ = std::exchange(o.fd_, -1);
  slot_ = std::exchange(o.slot_, -1);
  error_ = std::exchange(o.error_, 0);
  to_stdout_ = std::exchange(o.to_stdout_, false);
  direct_ = std::exchange(o.direct_, false);
  committed_ = std::exchange(o.committed_, false);
  fsync_ = std::exchange(o.fsync_, false);
  target_ = std::move(o.target_);
  dir_ = std::move(o.dir_);
  temp_path_ = std::move(o.temp_path_);
  final_path_ = std::move(o.final_path_);
  via_link_ = std::exchange(o.via_link_, false);
  keep_ = std::move(o.keep_);
  buf_ = std::move(o.buf_);
  len_ = std::exchange(o.len_, 0);
  o.target_.clear();
  o.dir_.clear();
  o.temp_path_.clear();
}

Error AtomicOutput::open(const std::string& target) { return open(target, OpenOptions{}); }

Error AtomicOutput::open(const std::string& target, const OpenOptions& options) {
  abort();
  error_ = 0;
  committed_ = false;
  fsync_ = options.fsync;
  to_stdout_ = false;
  direct_ = false;
  target_ = target;
  dir_.clear();

  // A path of thousands of bytes is shown by its ends, so the reason, at the
  // end of the line, is never cut off.
  auto shown = [](const std::string& p) {
    return p.size() <= 160 ? p : p.substr(0, 70) + "..." + p.substr(p.size() - 70);
  };
  auto fail = [&](const std::string& reason) { return Error("cannot write '" + shown(target) + "': " + reason); };

  if (target.empty()) return fail("empty file name");
  if (target.find('\0') != std::string::npos) return fail("file name contains a NUL byte");

  len_ = 0;

  if (target == "-") {
    if (stdout_was_closed()) return fail("standard output is closed (run without >&- or name a file)");
    buf_.reset(new char[kBufferSize]);
    fd_ = STDOUT_FILENO;
    to_stdout_ = true;
    return Error{};
  }

  // Through a symbolic link: the file it names, in the end, is written (the
  // temporary beside it, renamed over it), never the link itself.
  std::string path = target;
  struct stat st;
  via_link_ = false;
  keep_ = options.keep;
  if (::lstat(target.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    if (char* resolved = ::realpath(target.c_str(), nullptr)) {
      path = resolved;
      std::free(resolved);
      via_link_ = true;
    } else {
      const int e = errno;
      // /dev/stdout of a pipe: /proc/self/fd/1 names no path, but opens.
      if (::stat(target.c_str(), &st) == 0 && (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)))
        return open_direct(target, st);
      if (e == ENOENT) return fail("it is a symbolic link to a file or directory that does not exist");
      return fail("cannot resolve the symbolic link: " + errstr(e));
    }
  }

  const std::size_t slash = path.rfind('/');
  const std::string prefix = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if (slash == std::string::npos)
    dir_ = ".";
  else if (slash == 0)
    dir_ = "/";
  else
    dir_ = path.substr(0, slash);

  if (base.empty() || base == "." || base == "..") return fail("path names a directory, not a file");

  if (::stat(dir_.c_str(), &st) != 0) {
    const int e = errno;
    if (e == ENOENT) return fail("directory '" + dir_ + "' does not exist");
    return fail("cannot access directory '" + shown(dir_) + "': " + errstr(e));
  }
  if (!S_ISDIR(st.st_mode)) return fail("'" + dir_ + "' is not a directory");
  st.st_mode = 0;
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return fail("it is a directory");
    // A terminal, /dev/null, a FIFO (a pipe): written directly, never replaced.
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return open_direct(path, st);
    // rename() would replace a socket or a disk by a file.
    if (!S_ISREG(st.st_mode)) return fail("it exists and is not a regular file, a device or a FIFO (a socket?)");
  }
  const bool protected_file = S_ISREG(st.st_mode) && ((st.st_mode & 0222) == 0 || ::access(path.c_str(), W_OK) != 0);
  const bool replacing = S_ISREG(st.st_mode);
  const mode_t old_mode = st.st_mode & 07777;
  const uid_t old_uid = st.st_uid;
  const gid_t old_gid = st.st_gid;
  // Never create (and rename) a file in a system directory: /dev, /proc, /sys.
  if (char* real_dir = ::realpath(dir_.c_str(), nullptr)) {
    const std::string d = real_dir;
    std::free(real_dir);
    for (const char* sys : {"/dev", "/proc", "/sys"}) {
      const std::size_t len = std::strlen(sys);
      if (d.compare(0, len, sys) == 0 && (d.size() == len || (d[len] == '/' && std::string(sys) != "/dev")))
        return fail("will not create a file in the system directory '" + d + "'");
    }
  }
  if (::access(dir_.c_str(), W_OK | X_OK) != 0) {
    const int e = errno;
    return fail("directory '" + shown(dir_) + "' is not writable: " + errstr(e));
  }
  if (protected_file && !options.force) return fail("the file is write-protected; give --force to replace it");

  // Keep the temp name within NAME_MAX (255) even for long base names, and the whole
  // path within PATH_MAX (4096 with its NUL): for a target of about 4,080 bytes the
  // temporary's name is shortened (down to "..tmp.XXXXXX") rather than the write refused.
  std::size_t keep_chars = std::min<std::size_t>(base.size(), 200);
  constexpr std::size_t kPathMax = 4095, kTempExtra = 1 + 5 + 6;  // "." ".tmp." "XXXXXX"
  if (prefix.size() + kTempExtra + keep_chars > kPathMax)
    keep_chars = prefix.size() + kTempExtra > kPathMax ? 0 : kPathMax - prefix.size() - kTempExtra;
  std::string tmpl = prefix + "." + base.substr(0, keep_chars) + ".tmp.XXXXXX";
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  buf_.reset(new char[kBufferSize]);  // before mkostemp: a throw leaks nothing
  final_path_ = path;
  // Registered before it exists: a signal between mkostemp and registration
  // would leave it behind. The name is complete only after mkostemp, so the
  // slot is filled after, with signals blocked in between.
  sigset_t all, old;
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, &old);
  if (!begin_temp_creation()) {  // another thread is handling a terminating signal
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    buf_.reset();
    return fail("the program is being terminated by a signal");
  }
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  const int e = errno;
  if (fd >= 0) slot_ = register_temp_file(name.data());
  end_temp_creation();
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (fd < 0) {
    buf_.reset();
    return fail("cannot create temporary file in '" + shown(dir_) + "': " + errstr(e) +
                (e == ENAMETOOLONG ? " (the temporary's name, ." + base.substr(0, 20) +
                                         "....tmp.XXXXXX, is longer than the path allows)"
                                   : ""));
  }
  fd_ = fd;
  temp_path_.assign(name.data());
  // mkstemp creates 0600. A file replaced keeps its mode, and (run as root)
  // its owner and group, as if it had been rewritten in place (issue 26 F);
  // a new file gets the permissions a plain open() would.
  if (replacing) {
    if (::geteuid() == 0) (void)::fchown(fd, old_uid, old_gid);
    (void)::fchmod(fd, old_mode);
  } else {
    (void)::fchmod(fd, static_cast<mode_t>(0666 & ~current_umask()));
  }
  return Error{};
}

Error AtomicOutput::open_direct(const std::string& path, const struct stat& st) {
  // O_NONBLOCK: a FIFO without a reader fails at once (ENXIO) instead of
  // blocking forever; cleared again for the writes.
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    if (e == ENXIO && S_ISFIFO(st.st_mode))
      return Error("cannot write '" + target_ + "': it is a FIFO (a pipe) that nobody reads");
    return Error("cannot write '" + target_ + "': " + errstr(e));
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) (void)::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  buf_.reset(new char[kBufferSize]);
  fd_ = fd;
  direct_ = true;
  return Error{};
}

bool AtomicOutput::write_all(const char* p, std::size_t n) noexcept {
  while (n > 0) {
    const ssize_t r = ::write(fd_, p, n);
    if (r < 0) {
      if (errno == EINTR) continue;
      if (error_ == 0) error_ = errno;
      note_write_failure(target_, error_);
      return false;
    }
    if (r == 0) {  // should not happen for regular files; avoid spinning
      if (error_ == 0) error_ = EIO;
      note_write_failure(target_, error_);
      return false;
    }
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

bool AtomicOutput::flush_buffer() noexcept {
  if (len_ == 0) return error_ == 0;
  const std::size_t n = std::exchange(len_, 0);
  if (error_ != 0) return false;
  return write_all(buf_.get(), n);
}

bool AtomicOutput::write(const char* data, std::size_t n) {
  if (fd_ < 0) {
    if (error_ == 0) error_ = EBADF;
    return false;
  }
  if (error_ != 0) return false;
  if (n == 0) return true;
  if (n <= kBufferSize - len_) {
    std::memcpy(buf_.get() + len_, data, n);
    len_ += n;
    return true;
  }
  if (!flush_buffer()) return false;
  if (n >= kBufferSize) return write_all(data, n);
  std::memcpy(buf_.get(), data, n);
  len_ = n;
  return true;
}

Error AtomicOutput::commit() {
  if (fd_ < 0)
    return Error(committed_ ? "cannot commit '" + target_ + "': already committed"
                            : std::string("cannot commit: output is not open"));
  auto fail = [&](const std::string& reason) {
    Error e("cannot write '" + target_ + "': " + reason);
    abort();
    return e;
  };

  if (!flush_buffer()) return fail("write failed: " + errstr(error_));

  if (to_stdout_) {
    fd_ = -1;
    to_stdout_ = false;
    committed_ = true;
    buf_.reset();
    return Error{};
  }
  if (direct_) {  // a device or FIFO: nothing to sync or rename
    const int fd = std::exchange(fd_, -1);
    direct_ = false;
    if (::close(fd) != 0 && errno != EINTR) {
      const int e = errno;
      return fail("close failed: " + errstr(e));
    }
    committed_ = true;
    buf_.reset();
    return Error{};
  }

  const std::string interrupted_msg = "interrupted by signal; temporary file removed";
  if (temp_file_removed_by_signal(slot_)) return fail(interrupted_msg);

  while (fsync_ && ::fsync(fd_) != 0) {  // durability only on request (--fsync); the rename is atomic anyway
    const int e = errno;
    if (e == EINTR) continue;
    return fail("fsync failed: " + errstr(e));
  }
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0 && errno != EINTR) {  // on Linux the fd is gone even on EINTR
    const int e = errno;
    return fail("close failed: " + errstr(e));
  }
  // The place decided at open() is still the place (issue 26 C): the link still names the file
  // it named, and no input has come to stand at the name since. (What remains is the window of
  // microseconds between this check and rename(2).)
  if (via_link_) {
    char* now = ::realpath(target_.c_str(), nullptr);
    const bool same = now != nullptr && final_path_ == now;
    std::free(now);
    if (!same) return fail("its symbolic link was changed while writing; nothing replaced");
  }
  struct stat st_now {};
  if (!keep_.empty() && ::stat(final_path_.c_str(), &st_now) == 0)
    for (const auto& [dev, ino] : keep_)
      if (static_cast<unsigned long long>(st_now.st_dev) == dev &&
          static_cast<unsigned long long>(st_now.st_ino) == ino)
        return fail("one of the run's inputs now stands at this name; nothing replaced");
  if (::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    const int e = errno;
    if (e == ENOENT && temp_file_removed_by_signal(slot_)) return fail(interrupted_msg);
    return fail("cannot rename temporary file '" + temp_path_ + "': " + errstr(e));
  }
  committed_ = true;
  // After the rename: if a signal arrives in between, the handler's unlink
  // of the (now nonexistent) temp path is harmless.
  unregister_temp_file(std::exchange(slot_, -1));
  temp_path_.clear();
  buf_.reset();

  // With --fsync, make the rename durable (best effort; some file systems refuse).
  const int dfd = fsync_ ? ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC) : -1;
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
  return Error{};
}

void AtomicOutput::abort() noexcept {
  if (fd_ >= 0 && !to_stdout_) ::close(fd_);
  fd_ = -1;
  to_stdout_ = false;
  direct_ = false;
  if (!temp_path_.empty() && !committed_) ::unlink(temp_path_.c_str());
  // Unregister after unlink: a signal in between only repeats the unlink.
  unregister_temp_file(std::exchange(slot_, -1));
  temp_path_.clear();
  buf_.reset();
  len_ = 0;
}

}  // namespace wmr::io

namespace wmr::io {

bool any_write_failed() noexcept { return g_write_failed.load(std::memory_order_relaxed); }

void clear_write_failed() noexcept {
  g_write_failed.store(false, std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(g_failure_mu);
  g_first_failure.clear();
}

std::string first_write_failure() {
  std::lock_guard<std::mutex> lock(g_failure_mu);
  return g_first_failure;
}

bool same_file(const std::string& a, const std::string& b) noexcept {
  struct stat sa, sb;
  if (a.empty() || b.empty() || a == "-" || b == "-") return false;
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino && S_ISREG(sa.st_mode);
}

}  // namespace wmr::io
