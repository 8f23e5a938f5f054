// RowSink: the numbers of every logged row of a run, as simulate() would
// write them to the CSV (trace_columns.hpp, csv_columns() order), handed over
// without formatting: for callers that keep the rows in memory (the Python
// module's numpy arrays) instead of a file.
#pragma once

#include "wmr/tools/trace_columns.hpp"

namespace wmr {
namespace tools {

class RowSink {
 public:
  virtual ~RowSink() = default;
  /// One logged row (every log_every steps, from step 0), of a double or a float run.
  virtual void row(const RowValues<double>& r) = 0;
  virtual void row(const RowValues<float>& r) = 0;
  /// A row of a plant where eq. (23) does not apply (f1, f2 n/a: MuJoCo's).
  virtual void row(const RowValues<double, false>& r) = 0;
};

}  // namespace tools
}  // namespace wmr
