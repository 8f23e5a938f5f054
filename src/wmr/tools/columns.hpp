// What a column of the tools' CSV files is described by. The two tables of
// columns are trace_columns.hpp (wmr_sim's trace, Python's arrays) and
// summary_columns.hpp (wmr_batch's summary, Python's result): each row names
// a column, gives its unit and meaning, and the getter that fills it.
// docs/CSV.md is generated from them (tests/docs/gen_reference.cpp) and
// tests/tools/test_columns.cpp checks that the files the tools write carry
// exactly those columns.
#pragma once

namespace wmr {
namespace tools {

/// One column: its name in the CSV header, its unit ("1" for a dimensionless
/// number, "count" for a whole number of things, "-" for text or flags) and
/// what it holds.
struct ColumnDoc {
  const char* name;
  const char* unit;
  const char* description;
};

}  // namespace tools
}  // namespace wmr
