// The column tables of src/wmr/tools/columns.hpp (docs/CSV.md is generated
// from them) name exactly the columns the tools write.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "wmr/tools/batch.hpp"
#include "wmr/tools/columns.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/scenario.hpp"

using namespace wmr;

TEST_CASE("columns.hpp: the trace table is csv_columns(), in order") {
  std::vector<std::string> documented;
  for (const tools::ColumnDoc& c : tools::kTraceColumns) documented.emplace_back(c.name);
  CHECK(documented == csv_columns());
}

TEST_CASE("columns.hpp: the summary table is the summary header's columns that are not options, in order") {
  std::set<std::string> option_columns;
  for (const options::Option& o : options::table())
    for (const std::string& c : options::columns(o)) option_columns.insert(c);
  std::vector<std::string> metrics;
  for (const std::string& c : batch::summary_columns())
    if (!option_columns.count(c)) metrics.push_back(c);
  std::vector<std::string> documented;
  for (const tools::ColumnDoc& c : tools::kSummaryColumns) documented.emplace_back(c.name);
  CHECK(documented == metrics);
}

TEST_CASE("columns.hpp: every row has a unit and a description") {
  for (const tools::ColumnDoc& c : tools::kTraceColumns) {
    INFO(c.name);
    CHECK(c.unit != nullptr);
    CHECK(!std::string(c.unit).empty());
    CHECK(std::string(c.description).size() > 5);
  }
  for (const tools::ColumnDoc& c : tools::kSummaryColumns) {
    INFO(c.name);
    CHECK(c.unit != nullptr);
    CHECK(!std::string(c.unit).empty());
    CHECK(std::string(c.description).size() > 5);
  }
}
