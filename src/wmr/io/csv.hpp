// wmr-asmc -- crash-safe CSV output.
//
// AtomicOutput writes a file so that the target path never holds a partial
// file: data goes to a hidden temporary file in the target's directory
// (`<dir>/.<basename>.tmp.XXXXXX`), and only commit() renames it over the
// target (rename(2) within one directory is atomic).  Until commit() succeeds
// an existing target keeps its old content; a missing target stays missing.
//
// CsvWriter formats rows of numbers into an AtomicOutput using std::to_chars
// (shortest round-trip form), without iostreams and without allocating per
// row.
//
// Signals: install_cleanup_on_signals() installs SIGINT/SIGTERM handlers that
// unlink the temporary file of every open AtomicOutput.
//   * SIGINT : temp files are removed and interrupted() becomes true; the
//              program keeps running so its loop can poll interrupted(),
//              print a message and exit non-zero.  commit() of an output
//              whose temp file was removed fails ("interrupted ...").
//              A second SIGINT terminates the process with the default action.
//   * SIGTERM: temp files are removed, then the signal is re-raised with the
//              default action (the process terminates as usual).
//   * SIGKILL (and power loss, etc.) cannot be caught: the hidden temporary
//     file may remain in the directory, but the target is never partial.
// Signals that are ignored (SIG_IGN, e.g. background jobs / nohup) when
// install_cleanup_on_signals() is called stay ignored.
//
// POSIX/Linux only.  An AtomicOutput object is not thread-safe; different
// objects may be used from different threads.

#pragma once

#include <charconv>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace wmr::io {

// Upper bound of characters produced by format_double / format_float and any
// integer field (the longest double is 24 chars, e.g. "-2.2250738585072014e-308").
constexpr std::size_t kMaxNumberChars = 32;

// Shortest round-trip representation of v (std::to_chars, plain format):
// 0.1 -> "0.1", 1.0 -> "1", -0.0 -> "-0", 1e300 -> "1e+300".
// Non-finite values: "nan" (any NaN, sign dropped), "inf", "-inf".
// Writes no terminating NUL.  Returns the number of chars written, or 0 if
// cap is too small (cap >= kMaxNumberChars is always enough).
std::size_t format_double(char* buf, std::size_t cap, double v) noexcept;
// Same for float: shortest form that round-trips *as float* (0.1f -> "0.1").
std::size_t format_float(char* buf, std::size_t cap, float v) noexcept;

// Install the SIGINT/SIGTERM cleanup handlers described above.  Call once,
// early in main(); calling again re-installs them.
void install_cleanup_on_signals() noexcept;
// True once a SIGINT was received by the handler.  Async-signal-safe.
bool interrupted() noexcept;
// Reset the flag (mainly for tests).
void clear_interrupted() noexcept;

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
    // On failure returns false and sets `error` to one line such as
    //   cannot write 'out/x.csv': directory 'out' does not exist
    //   cannot write 'out/x.csv': directory 'out' is not writable: Permission denied
    // If *this was already open, the previous output is aborted first.
    bool open(const std::string& target, std::string& error);

    // Buffered write.  Returns false if this or any earlier write failed (the
    // first error is kept and reported by commit()) or if not open.
    bool write(const char* data, std::size_t n);
    bool write(std::string_view s) { return write(s.data(), s.size()); }

    // flush, fsync, close, rename(temp, target) (then best-effort fsync of the
    // directory).  On any failure the temp file is removed, `error` is set to
    // one readable line and false is returned; the target is left untouched.
    bool commit(std::string& error);

    // Discard everything: close and unlink the temp file (target untouched).
    // Safe to call at any time, also after commit (then it does nothing).
    void abort() noexcept;

    bool is_open() const noexcept { return fd_ >= 0; }
    bool committed() const noexcept { return committed_; }
    bool good() const noexcept { return error_ == 0; }  // no write error so far
    int  error_code() const noexcept { return error_; } // first errno, 0 if none
    bool is_stdout() const noexcept { return to_stdout_; }
    const std::string& target() const noexcept { return target_; }
    // Path of the hidden temp file while open; empty for stdout, after
    // commit() and after abort().
    const std::string& temp_path() const noexcept { return temp_path_; }

private:
    bool flush_buffer() noexcept;
    bool write_all(const char* p, std::size_t n) noexcept;
    void take(AtomicOutput& other) noexcept;

    int fd_ = -1;
    int slot_ = -1;        // index in the signal-cleanup registry, -1 if none
    int error_ = 0;        // first errno of a failed write
    bool to_stdout_ = false;
    bool committed_ = false;
    std::string target_;
    std::string dir_;
    std::string temp_path_;
    std::unique_ptr<char[]> buf_;
    std::size_t len_ = 0;
};

// Formats comma-separated rows, '\n' line ends, no trailing comma.
// Every completed row (end_row()) is handed to the AtomicOutput immediately,
// so it is safe to commit() the output right after the last end_row().
// The writer keeps a pointer to the AtomicOutput: do not move or destroy the
// output while a writer uses it.  Write errors are sticky in the output; check
// good() in long loops or just rely on commit() reporting them.
class CsvWriter {
public:
    explicit CsvWriter(AtomicOutput& out) noexcept : out_(&out) {}
    // Rows into memory (appended to `sink`), the same bytes as into a file:
    // for formatting rows on one thread and writing them from another
    // (rows_formatted_elsewhere()).
    explicit CsvWriter(std::string& sink) noexcept : sink_(&sink) {}
    ~CsvWriter();  // flush()es a pending (unfinished) row, if any
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    // Write a header line.  Names containing ',', '"', CR or LF are quoted
    // (RFC 4180); others are written verbatim.
    void header(std::initializer_list<const char*> names);
    void header(const std::vector<std::string>& names);

    void field(double v);
    void field(float v);
    // Any integer type (int, long, long long, int64_t, size_t, ...).
    template <class T,
              std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
    void field(T v) {
        static_assert(sizeof(T) <= 8, "integer type too wide");
        char* p = begin_field();
        len_ = static_cast<std::size_t>(std::to_chars(p, p + kMaxNumberChars, v).ptr - buf_);
    }
    void field(bool) = delete;  // ambiguous intent; write 0/1 as int

    // A text field, quoted if needed (see header()).
    void text(std::string_view s);

    void end_row();
    // Complete rows formatted by another writer (over a string), `rows` of
    // them: pending bytes are handed on first, so the order is kept.
    void rows_formatted_elsewhere(std::string_view bytes, std::size_t rows);
    // Hand any pending bytes to the output (normally not needed).
    void flush();

    bool good() const noexcept { return sink_ != nullptr || out_->good(); }
    std::size_t rows() const noexcept { return rows_; }  // end_row() calls (header included)

private:
    static constexpr std::size_t kCap = 4096;
    char* begin_field();
    void emit(const char* p, std::size_t n);  // to the sink or the output
    void put(const char* p, std::size_t n);
    void put(char c);

    AtomicOutput* out_ = nullptr;  // exactly one of out_ and sink_ is set
    std::string* sink_ = nullptr;
    std::size_t len_ = 0;
    std::size_t fields_ = 0;  // fields in the current row
    std::size_t rows_ = 0;
    char buf_[kCap];
};

}  // namespace wmr::io
