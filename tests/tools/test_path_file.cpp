// A user's path file (src/wmr/tools/path_file.hpp): what it reads, and every
// refusal naming the file and line.
#include <cmath>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "test_files.hpp"
#include "wmr/tools/path_file.hpp"

using namespace wmr;

namespace {
void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}
}  // namespace

TEST_CASE("path file: header in any order, comments, CRLF, extra columns") {
  wmr_test::TempDir dir;
  write_text(dir / "p.csv", "# my path\r\nx,label,t,y\r\n0,a,0,0\r\n1,b,1,0.5\r\n2,c,2,2\r\n\r\n3,d,3.5,4.5\r\n");
  const Result<PathSamples> r = read_path_csv(dir / "p.csv");
  REQUIRE(r.ok());
  CHECK(r.value().t == std::vector<double>{0, 1, 2, 3.5});
  CHECK(r.value().x == std::vector<double>{0, 1, 2, 3});
  CHECK(r.value().y == std::vector<double>{0, 0.5, 2, 4.5});
  // The spline through them interpolates every sample.
  const SplinePath<double> sp(r.value());
  for (std::size_t i = 1; i < 4; ++i) CHECK(sp.view().eval(r.value().t[i]).p[1] == Approx(r.value().y[i]));
  // Cached: the same samples object for the same file.
  const auto a = load_path_cached(dir / "p.csv"), b = load_path_cached(dir / "p.csv");
  REQUIRE(a.ok());
  CHECK(a.value().get() == b.value().get());
  CHECK(a.value()->peak_speed == Approx(std::hypot(1.0, 1.5)));  // (1, 0.5) -> (2, 2) in 1 s
  // Rewritten (another size): read again, not the first content kept.
  write_text(dir / "p.csv", "t,x,y\n0,0,0\n1,1,0\n2,2,0\n3,3,0\n4,4,0\n");
  const auto c = load_path_cached(dir / "p.csv");
  REQUIRE(c.ok());
  CHECK(c.value()->t.size() == 5);
}

TEST_CASE("path file: a UTF-8 byte-order mark before the header is read past") {
  wmr_test::TempDir dir;
  write_text(dir / "bom.csv", "\xEF\xBB\xBFt,x,y\r\n0,0,0\r\n1,1,0\r\n2,2,0\r\n3,3,0\r\n");
  const Result<PathSamples> r = read_path_csv(dir / "bom.csv");
  REQUIRE(r.ok());
  CHECK(r.value().t.size() == 4);
  // Elsewhere than the start it is not a header's name.
  write_text(dir / "mid.csv", "t,\xEF\xBB\xBFx,y\n0,0,0\n");
  CHECK(!read_path_csv(dir / "mid.csv").ok());
}

TEST_CASE("path file: a 50 m/s segment is the bound, not beyond it") {
  wmr_test::TempDir dir;
  write_text(dir / "fast.csv", "t,x,y\n0,0,0\n1,50,0\n2,100,0\n3,150,0\n");
  const Result<PathSamples> r = read_path_csv(dir / "fast.csv");
  REQUIRE(r.ok());
  CHECK(r.value().peak_speed == 50);
  CHECK(r.value().peak_line == 3);
}

TEST_CASE("path file: bad files are refused with the file and the line") {
  wmr_test::TempDir dir;
  struct Bad {
    const char* text;
    const char* says;
  };
  const Bad bad[] = {
      {"t,x,y\n0,0,0\n1,1,1\n1,2,2\n3,3,3\n", ":4: t = 1 does not increase"},
      {"t,x,y\n0,0,0\n2,1,1\n1,2,2\n3,3,3\n", ":4: t = 1 does not increase"},
      {"t,x,y\n0,0,0\n1,1,1\n2,2,2\n", "3 samples, too short (at least 4)"},
      {"", "empty"},
      {"# only a comment\n", "empty"},
      {"time,x,y\n0,0,0\n", ":1: a column 'time' but no 't'"},
      {"a,b,c\n0,0,0\n", ":1: the first line must be a header naming the columns t, x and y"},
      {"t,x,y\n0,0,0\n1,1\n", ":3: 2 fields, the header has 3"},
      {"t,x,y\n0,0,0\n1,nan,1\n", ":3: x 'nan' is not a finite number"},
      {"t,x,y\n0,0,0\n1,1e300,1\n", ":3: x '1e300' is not a finite number within 1e6"},
      {"t,x,y\n0,0,0\n1,0x10,1\n", ":3: x '0x10' is not a finite number"},
      {"t,x,y\n0,0,0\n1,,1\n", ":3: x '' is not a finite number"},
      {"t,x,y\n0,0,0\n1,1,1 2\n", ":3: y '1 2' is not a finite number"},
      // Physical bounds (path_file.hpp): spacing, speed; subnormal numbers.
      {"t,x,y\n0,0,0\n1e-300,0,0\n2,1,1\n3,2,2\n", ":3: t = 1e-300 is 1e-300 s after the previous sample"},
      {"t,x,y\n0,0,0\n1,0,0\n1.0000005,0,0\n3,2,2\n", ":4: t = 1.0000005 is"},
      {"t,x,y\n0,0,0\n0.001,1000,0\n2,1,1\n3,2,2\n", ":3: the path moves at 1e+06 m/s"},
      {"t,x,y\n0,0,0\n1,0,0\n2,50.5,0\n3,51,0\n", ":4: the path moves at 50.5 m/s"},
      {"t,x,y\n0,0,0\n0.001,0.02,0\n0.002,0.02,0\n3,1,0\n", ":4: the path accelerates at 20000 m/s^2"},
      {"t,x,y\n0,0,0\n1,1e-310,0\n", ":3: x '1e-310' is not a finite number"},
  };
  for (const Bad& b : bad) {
    write_text(dir / "bad.csv", b.text);
    const Result<PathSamples> r = read_path_csv(dir / "bad.csv");
    INFO(b.text << " -> " << r.error().message());
    REQUIRE(!r.ok());
    CHECK(r.error().message().find("bad.csv") != std::string::npos);
    CHECK(r.error().message().find(b.says) != std::string::npos);
    CHECK(r.error().message().find('\n') == std::string::npos);
  }
  write_text(dir / "nul.csv", std::string("t,x,y\n0,0,0\n1,\0,1\n", 18));
  CHECK(read_path_csv(dir / "nul.csv").error().message().find("NUL") != std::string::npos);
  CHECK(read_path_csv(dir / "missing.csv").error().message().find("no such file") != std::string::npos);
  CHECK(read_path_csv(dir.path).error().message().find("not a regular file") != std::string::npos);
  CHECK(read_path_csv("/dev/null").error().message().find("not a regular file") != std::string::npos);
}
