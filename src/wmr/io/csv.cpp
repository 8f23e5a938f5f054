// wmr-asmc -- crash-safe CSV output (see csv.hpp).

#include "wmr/io/csv.hpp"

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace wmr::io {

// ---------------------------------------------------------------------------
// Number formatting
// ---------------------------------------------------------------------------

namespace {

std::size_t put_literal(char* buf, std::size_t cap, const char* s, std::size_t n) noexcept {
    if (cap < n) return 0;
    std::memcpy(buf, s, n);
    return n;
}

template <class F>
std::size_t format_floating(char* buf, std::size_t cap, F v) noexcept {
    // libstdc++ prints a negative NaN as "-nan"; normalise to "nan".
    if (std::isnan(v)) return put_literal(buf, cap, "nan", 3);
    const std::to_chars_result r = std::to_chars(buf, buf + cap, v);
    if (r.ec != std::errc{}) return 0;
    return static_cast<std::size_t>(r.ptr - buf);
}

}  // namespace

std::size_t format_double(char* buf, std::size_t cap, double v) noexcept {
    return format_floating(buf, cap, v);
}

std::size_t format_float(char* buf, std::size_t cap, float v) noexcept {
    return format_floating(buf, cap, v);
}

// ---------------------------------------------------------------------------
// Signal cleanup registry
//
// Fixed-size, statically allocated: the handler only does lock-free atomic
// operations, unlink(2), sigaction(2) and raise(3), all async-signal-safe.
// Slot states: free -> claimed (path being copied) -> active -> (removed by
// the handler) -> free.
// ---------------------------------------------------------------------------

namespace {

static_assert(ATOMIC_INT_LOCK_FREE == 2, "need lock-free atomic<int> for the signal handler");

constexpr int kSlots = 32;
constexpr std::size_t kSlotPathMax = 4096;  // PATH_MAX on Linux
enum SlotState : int { kFree = 0, kClaimed = 1, kActive = 2, kRemoved = 3 };

std::atomic<int> g_slot_state[kSlots];       // static storage: zero == kFree
char g_slot_path[kSlots][kSlotPathMax];
std::atomic<int> g_interrupted{0};

int register_temp(const std::string& path) noexcept {
    if (path.size() >= kSlotPathMax) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (g_slot_state[i].compare_exchange_strong(expected, kClaimed, std::memory_order_acq_rel)) {
            std::memcpy(g_slot_path[i], path.c_str(), path.size() + 1);
            g_slot_state[i].store(kActive, std::memory_order_release);
            return i;
        }
    }
    return -1;  // registry full: output still works, just no signal cleanup
}

void unregister_temp(int slot) noexcept {
    if (slot >= 0) g_slot_state[slot].store(kFree, std::memory_order_release);
}

bool removed_by_signal(int slot) noexcept {
    return slot >= 0 && g_slot_state[slot].load(std::memory_order_acquire) == kRemoved;
}

void cleanup_signal_handler(int sig) {
    const int saved_errno = errno;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kActive;
        if (g_slot_state[i].compare_exchange_strong(expected, kRemoved, std::memory_order_acq_rel))
            ::unlink(g_slot_path[i]);
    }
    if (sig == SIGINT && g_interrupted.exchange(1) == 0) {
        errno = saved_errno;
        return;  // first SIGINT: let the application stop cleanly
    }
    // SIGTERM, or a second SIGINT: terminate with the default action.  The
    // signal is blocked while we are in the handler, so it is delivered as
    // soon as the handler returns.
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = SIG_DFL;
    sigemptyset(&sa.sa_mask);
    ::sigaction(sig, &sa, nullptr);
    ::raise(sig);
    errno = saved_errno;
}

}  // namespace

void install_cleanup_on_signals() noexcept {
    for (int sig : {SIGINT, SIGTERM}) {
        struct sigaction old;
        if (::sigaction(sig, nullptr, &old) == 0 && !(old.sa_flags & SA_SIGINFO) &&
            old.sa_handler == SIG_IGN)
            continue;  // keep signals ignored (nohup, background jobs)
        struct sigaction sa;
        std::memset(&sa, 0, sizeof sa);
        sa.sa_handler = cleanup_signal_handler;
        sigfillset(&sa.sa_mask);  // no nesting of our handler with other signals
        sa.sa_flags = SA_RESTART;
        ::sigaction(sig, &sa, nullptr);
    }
}

bool interrupted() noexcept { return g_interrupted.load(std::memory_order_relaxed) != 0; }

void clear_interrupted() noexcept { g_interrupted.store(0, std::memory_order_relaxed); }

// ---------------------------------------------------------------------------
// AtomicOutput
// ---------------------------------------------------------------------------

namespace {

std::string errstr(int e) { return std::generic_category().message(e); }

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
    committed_ = std::exchange(o.committed_, false);
    target_ = std::move(o.target_);
    dir_ = std::move(o.dir_);
    temp_path_ = std::move(o.temp_path_);
    buf_ = std::move(o.buf_);
    len_ = std::exchange(o.len_, 0);
    o.target_.clear();
    o.dir_.clear();
    o.temp_path_.clear();
}

bool AtomicOutput::open(const std::string& target, std::string& error) {
    abort();
    error.clear();
    error_ = 0;
    committed_ = false;
    to_stdout_ = false;
    target_ = target;
    dir_.clear();

    auto fail = [&](const std::string& reason) {
        error = "cannot write '" + target + "': " + reason;
        return false;
    };

    if (target.empty()) return fail("empty file name");
    if (target.find('\0') != std::string::npos) return fail("file name contains a NUL byte");

    len_ = 0;

    if (target == "-") {
        buf_.reset(new char[kBufferSize]);
        fd_ = STDOUT_FILENO;
        to_stdout_ = true;
        return true;
    }

    const std::size_t slash = target.rfind('/');
    const std::string prefix = slash == std::string::npos ? std::string() : target.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
    if (slash == std::string::npos) dir_ = ".";
    else if (slash == 0) dir_ = "/";
    else dir_ = target.substr(0, slash);

    if (base.empty() || base == "." || base == "..")
        return fail("path names a directory, not a file");

    struct stat st;
    if (::stat(dir_.c_str(), &st) != 0) {
        const int e = errno;
        if (e == ENOENT) return fail("directory '" + dir_ + "' does not exist");
        return fail("cannot access directory '" + dir_ + "': " + errstr(e));
    }
    if (!S_ISDIR(st.st_mode)) return fail("'" + dir_ + "' is not a directory");
    if (::stat(target.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        return fail("it is a directory");
    if (::access(dir_.c_str(), W_OK | X_OK) != 0) {
        const int e = errno;
        return fail("directory '" + dir_ + "' is not writable: " + errstr(e));
    }

    // Keep the temp name within NAME_MAX (255) even for long base names.
    std::string tmpl = prefix + "." + base.substr(0, 200) + ".tmp.XXXXXX";
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    buf_.reset(new char[kBufferSize]);  // before mkostemp: a throw leaks nothing
    const int fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        buf_.reset();
        return fail("cannot create temporary file in '" + dir_ + "': " + errstr(e));
    }
    fd_ = fd;
    temp_path_.assign(name.data());
    // mkstemp creates 0600; give the file the permissions a plain open() would.
    (void)::fchmod(fd, static_cast<mode_t>(0666 & ~current_umask()));
    slot_ = register_temp(temp_path_);
    return true;
}

bool AtomicOutput::write_all(const char* p, std::size_t n) noexcept {
    while (n > 0) {
        const ssize_t r = ::write(fd_, p, n);
        if (r < 0) {
            if (errno == EINTR) continue;
            if (error_ == 0) error_ = errno;
            return false;
        }
        if (r == 0) {  // should not happen for regular files; avoid spinning
            if (error_ == 0) error_ = EIO;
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

bool AtomicOutput::commit(std::string& error) {
    error.clear();
    if (fd_ < 0) {
        error = committed_ ? "cannot commit '" + target_ + "': already committed"
                           : std::string("cannot commit: output is not open");
        return false;
    }
    auto fail = [&](const std::string& reason) {
        error = "cannot write '" + target_ + "': " + reason;
        abort();
        return false;
    };

    if (!flush_buffer()) return fail("write failed: " + errstr(error_));

    if (to_stdout_) {
        fd_ = -1;
        to_stdout_ = false;
        committed_ = true;
        buf_.reset();
        return true;
    }

    const std::string interrupted_msg = "interrupted by signal; temporary file removed";
    if (removed_by_signal(slot_)) return fail(interrupted_msg);

    while (::fsync(fd_) != 0) {
        const int e = errno;
        if (e == EINTR) continue;
        return fail("fsync failed: " + errstr(e));
    }
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0 && errno != EINTR) {  // on Linux the fd is gone even on EINTR
        const int e = errno;
        return fail("close failed: " + errstr(e));
    }
    if (::rename(temp_path_.c_str(), target_.c_str()) != 0) {
        const int e = errno;
        if (e == ENOENT && removed_by_signal(slot_)) return fail(interrupted_msg);
        return fail("cannot rename temporary file '" + temp_path_ + "': " + errstr(e));
    }
    committed_ = true;
    // After the rename: if a signal arrives in between, the handler's unlink
    // of the (now nonexistent) temp path is harmless.
    unregister_temp(std::exchange(slot_, -1));
    temp_path_.clear();
    buf_.reset();

    // Make the rename durable (best effort; some file systems refuse).
    const int dfd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)::fsync(dfd);
        ::close(dfd);
    }
    return true;
}

void AtomicOutput::abort() noexcept {
    if (fd_ >= 0 && !to_stdout_) ::close(fd_);
    fd_ = -1;
    to_stdout_ = false;
    if (!temp_path_.empty() && !committed_) ::unlink(temp_path_.c_str());
    // Unregister after unlink: a signal in between only repeats the unlink.
    unregister_temp(std::exchange(slot_, -1));
    temp_path_.clear();
    buf_.reset();
    len_ = 0;
}

// ---------------------------------------------------------------------------
// CsvWriter
// ---------------------------------------------------------------------------

CsvWriter::~CsvWriter() { flush(); }

void CsvWriter::flush() {
    if (len_ > 0) out_->write(buf_, len_);
    len_ = 0;
}

char* CsvWriter::begin_field() {
    if (len_ + kMaxNumberChars + 1 > kCap) flush();
    if (fields_++ > 0) buf_[len_++] = ',';
    return buf_ + len_;
}

void CsvWriter::put(char c) {
    if (len_ == kCap) flush();
    buf_[len_++] = c;
}

void CsvWriter::put(const char* p, std::size_t n) {
    if (n > kCap - len_) {
        flush();
        if (n >= kCap) {
            out_->write(p, n);
            return;
        }
    }
    std::memcpy(buf_ + len_, p, n);
    len_ += n;
}

void CsvWriter::field(double v) {
    char* p = begin_field();
    len_ += format_double(p, kMaxNumberChars, v);
}

void CsvWriter::field(float v) {
    char* p = begin_field();
    len_ += format_float(p, kMaxNumberChars, v);
}

void CsvWriter::text(std::string_view s) {
    if (fields_++ > 0) put(',');
    if (s.find_first_of(",\"\r\n") == std::string_view::npos) {
        put(s.data(), s.size());
        return;
    }
    put('"');
    for (char c : s) {
        if (c == '"') put('"');
        put(c);
    }
    put('"');
}

void CsvWriter::end_row() {
    put('\n');
    fields_ = 0;
    ++rows_;
    flush();  // complete rows always reach the output (safe to commit)
}

void CsvWriter::header(std::initializer_list<const char*> names) {
    for (const char* n : names) text(n ? std::string_view(n) : std::string_view());
    end_row();
}

void CsvWriter::header(const std::vector<std::string>& names) {
    for (const std::string& n : names) text(n);
    end_row();
}

}  // namespace wmr::io
