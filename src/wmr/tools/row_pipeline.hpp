// RowPipeline: a run's CSV rows formatted on a helper thread while the loop
// runs (see the class comment). A row type is anything with
// `set(const Record&)` (take the numbers of one step) and
// `write(io::CsvWriter&) const` (format them) and `kMaxBytes` (a reserve for one
// formatted row); the bytes written are those of
// formatting every row in the loop.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "wmr/io/csv_writer.hpp"

namespace wmr {
namespace tools {

/// Formats the CSV rows on a helper thread while the loop runs: the loop fills
/// chunks of rows, the helper formats full chunks in order into the writer
/// and hands them back (a few chunks in rotation, one lock per chunk).
/// Formatting a row costs more than a step, so the helper would be the
/// bottleneck: when it already has a chunk waiting, the loop formats the
/// chunk it just filled itself, into memory, and the helper only writes those
/// bytes in their turn. The work splits about evenly between the two threads.
/// The bytes written are exactly those of formatting in the loop; only the
/// writer is touched by the helper, and finish() returns once every row is
/// written.
template <class Row>
class RowPipeline {
 public:
  static constexpr std::size_t kChunkRows = 512;
  static constexpr std::size_t kChunks = 4;

  /// Worth a thread: a long run, alone in the process (`alone`: no other
  /// run in it, and a second CPU to run on).
  static bool worthwhile(std::int64_t rows, bool alone) noexcept {
    return rows >= static_cast<std::int64_t>(2 * kChunkRows) && alone;
  }

  /// Starts the helper; throws std::system_error (or std::bad_alloc) if it cannot.
  explicit RowPipeline(io::CsvWriter& csv) : csv_(csv), chunks_(kChunks), bytes_(kChunks) {
    for (std::vector<Row>& c : chunks_) c.resize(kChunkRows);
    for (std::string& b : bytes_) b.reserve(kChunkRows * Row::kMaxBytes);
    for (std::size_t i = 0; i < kChunks; ++i) free_[i] = i;
    n_free_ = kChunks;
    cur_ = take_free();
    helper_ = std::thread([this] { consume(); });
  }
  RowPipeline(const RowPipeline&) = delete;
  RowPipeline& operator=(const RowPipeline&) = delete;
  ~RowPipeline() {
    try {
      finish();
    } catch (...) {  // run_loop calls finish() itself; this is only the unwinding path
    }
  }

  template <class Record>
  void add(const Record& r) {
    chunks_[cur_][fill_++].set(r);
    if (fill_ == kChunkRows) {
      if (helper_behind()) format_here(cur_, fill_);
      hand_over(cur_, fill_);
      cur_ = take_free();
      fill_ = 0;
    }
  }

  /// Write the remaining rows, stop and join the helper. Idempotent.
  void finish() {
    if (!helper_.joinable()) return;
    if (fill_ > 0) hand_over(cur_, fill_);
    fill_ = 0;
    {
      std::lock_guard<std::mutex> lock(m_);
      done_ = true;
    }
    full_cv_.notify_one();
    helper_.join();
  }

 private:
  std::size_t take_free() {
    std::unique_lock<std::mutex> lock(m_);
    free_cv_.wait(lock, [this] { return n_free_ > 0; });
    return free_[--n_free_];
  }

  /// The helper has a filled chunk queued besides the one it is working on.
  bool helper_behind() {
    std::lock_guard<std::mutex> lock(m_);
    return n_full_ > 0;
  }

  /// Format a chunk on this thread, into its byte buffer (then not empty).
  void format_here(std::size_t chunk, std::size_t rows) {
    io::CsvWriter mem(bytes_[chunk]);
    for (std::size_t i = 0; i < rows; ++i) chunks_[chunk][i].write(mem);
    mem.flush();
  }

  void hand_over(std::size_t chunk, std::size_t rows) {
    {
      std::lock_guard<std::mutex> lock(m_);
      full_[(full_head_ + n_full_) % kChunks] = {chunk, rows};
      ++n_full_;
    }
    full_cv_.notify_one();
  }

  /// Nothing here throws: a write error is kept by the AtomicOutput and
  /// reported by its commit().
  void consume() noexcept {
    for (;;) {
      Full job;
      {
        std::unique_lock<std::mutex> lock(m_);
        full_cv_.wait(lock, [this] { return n_full_ > 0 || done_; });
        if (n_full_ == 0) return;  // done and drained
        job = full_[full_head_];
        full_head_ = (full_head_ + 1) % kChunks;
        --n_full_;
      }
      std::string& bytes = bytes_[job.chunk];  // the chunk is ours until handed back
      if (!bytes.empty()) {                    // formatted by the loop
        csv_.rows_formatted_elsewhere(bytes, job.rows);
        bytes.clear();
      } else {
        for (std::size_t i = 0; i < job.rows; ++i) chunks_[job.chunk][i].write(csv_);
      }
      {
        std::lock_guard<std::mutex> lock(m_);
        free_[n_free_++] = job.chunk;
      }
      free_cv_.notify_one();
    }
  }

  struct Full {
    std::size_t chunk = 0, rows = 0;
  };

  io::CsvWriter& csv_;
  std::vector<std::vector<Row>> chunks_;
  std::vector<std::string> bytes_;  // a chunk formatted by the loop (format_here), else empty
  std::mutex m_;
  std::condition_variable full_cv_, free_cv_;
  std::size_t free_[kChunks]{};
  std::size_t n_free_ = 0;
  Full full_[kChunks]{};
  std::size_t full_head_ = 0, n_full_ = 0;
  bool done_ = false;
  std::size_t cur_ = 0, fill_ = 0;
  std::thread helper_;
};

}  // namespace tools
}  // namespace wmr
