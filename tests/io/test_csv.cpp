// Tests for wmr::io::AtomicOutput / CsvWriter / format_double / the signal
// cleanup (Catch2 v2).

#include "wmr/io/cleanup.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/random.hpp"
#include "test_files.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

using wmr::io::AtomicOutput;
using wmr::io::CsvWriter;
using wmr::io::format_double;
using wmr::io::format_float;
using wmr::io::kMaxNumberChars;

namespace {

// ---------------------------------------------------------------- helpers

// The Error's message into `err` (the tests check its text), true on success.
bool succeeded(std::string& err, const wmr::Error& e) {
  err = e.message();
  return e.ok();
}

using wmr::SplitMix64;

double bits_to_double(std::uint64_t b) {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}
std::uint64_t double_bits(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}
float bits_to_float(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}
std::uint32_t float_bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

std::string fmt(double v) {
  char buf[kMaxNumberChars];
  std::size_t n = format_double(buf, sizeof buf, v);
  return std::string(buf, n);
}
std::string fmtf(float v) {
  char buf[kMaxNumberChars];
  std::size_t n = format_float(buf, sizeof buf, v);
  return std::string(buf, n);
}

// Fewest significant decimal digits that round-trip v (nearest p-digit
// decimal is the best p-digit candidate, so the loop is exact).
int min_sig_digits(double v) {
  for (int p = 1; p <= 17; ++p) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*e", p - 1, v);
    if (double_bits(std::strtod(b, nullptr)) == double_bits(v)) return p;
  }
  return 17;
}
int min_sig_digits_f(float v) {
  for (int p = 1; p <= 9; ++p) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*e", p - 1, static_cast<double>(v));
    if (float_bits(std::strtof(b, nullptr)) == float_bits(v)) return p;
  }
  return 9;
}
// Significant digits in a to_chars-style string ("-1.25e-07" -> 3, "100" -> 1).
int sig_digits(const std::string& s) {
  std::string m = s.substr(0, s.find('e'));
  std::string d;
  for (char c : m)
    if (c >= '0' && c <= '9') d += c;
  std::size_t a = d.find_first_not_of('0');
  if (a == std::string::npos) return 1;
  std::size_t b = d.find_last_not_of('0');
  return static_cast<int>(b - a + 1);
}

using wmr_test::read_file;
using wmr_test::TempDir;

bool exists(const std::string& p) {
  struct stat st;
  return ::lstat(p.c_str(), &st) == 0;
}

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  REQUIRE(d != nullptr);
  while (dirent* e = ::readdir(d)) {
    std::string n = e->d_name;
    if (n != "." && n != "..") names.push_back(n);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

void write_file(const std::string& p, const std::string& content) {
  std::FILE* f = std::fopen(p.c_str(), "wb");
  REQUIRE(f != nullptr);
  REQUIRE(std::fwrite(content.data(), 1, content.size(), f) == content.size());
  REQUIRE(std::fclose(f) == 0);
}

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

std::string big_payload(std::size_t n) {
  std::string s;
  s.reserve(n);
  for (std::size_t i = 0; s.size() < n; ++i) s += std::to_string(i) + ",payload\n";
  s.resize(n);
  return s;
}

// Restore a signal's disposition on scope exit.
struct SignalGuard {
  int sig;
  struct sigaction old;
  explicit SignalGuard(int s) : sig(s) { ::sigaction(sig, nullptr, &old); }
  ~SignalGuard() { ::sigaction(sig, &old, nullptr); }
};

void set_default(int sig) {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = SIG_DFL;
  sigemptyset(&sa.sa_mask);
  ::sigaction(sig, &sa, nullptr);
}

}  // namespace

// ======================================================== number formatting

TEST_CASE("format_double: shortest form of known values", "[csv][format]") {
  CHECK(fmt(0.1) == "0.1");
  CHECK(fmt(1.0) == "1");
  CHECK(fmt(0.0) == "0");
  CHECK(fmt(-0.0) == "-0");
  CHECK(fmt(100.0) == "100");
  CHECK(fmt(2.5) == "2.5");
  CHECK(fmt(-1.5e-10) == "-1.5e-10");
  CHECK(fmt(0.3) == "0.3");
  CHECK(fmt(0.1 + 0.2) == "0.30000000000000004");
  CHECK(fmt(1.0 / 3.0) == "0.3333333333333333");
  CHECK(fmt(1e300) == "1e+300");
  CHECK(fmt(5e-324) == "5e-324");
  CHECK(fmt(DBL_MAX) == "1.7976931348623157e+308");
  CHECK(fmt(DBL_MIN) == "2.2250738585072014e-308");
  CHECK(fmt(-DBL_MIN).size() == 24);  // the longest double representation
}

TEST_CASE("format_double: non-finite values", "[csv][format]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(fmt(inf) == "inf");
  CHECK(fmt(-inf) == "-inf");
  CHECK(fmt(nan) == "nan");
  CHECK(fmt(std::copysign(nan, -1.0)) == "nan");
  CHECK(fmtf(std::numeric_limits<float>::infinity()) == "inf");
  CHECK(fmtf(-std::numeric_limits<float>::infinity()) == "-inf");
  CHECK(fmtf(std::numeric_limits<float>::quiet_NaN()) == "nan");
  CHECK(fmtf(std::copysign(std::numeric_limits<float>::quiet_NaN(), -1.0f)) == "nan");
  // what we print parses back
  CHECK(std::isnan(std::strtod(fmt(nan).c_str(), nullptr)));
  CHECK(std::strtod(fmt(-inf).c_str(), nullptr) == -inf);
}

TEST_CASE("format_double: too small buffer returns 0, exact fit works", "[csv][format]") {
  char buf[8];
  CHECK(format_double(buf, 2, 0.125) == 0);
  CHECK(format_double(buf, 3, 0.5) == 3);
  CHECK(std::string(buf, 3) == "0.5");
  CHECK(format_double(buf, 2, std::nan("")) == 0);
  CHECK(format_double(buf, 3, std::nan("")) == 3);
}

TEST_CASE("format_double: round trip is bit-exact and shortest", "[csv][format]") {
  std::vector<double> values = {0.0,
                                -0.0,
                                0.1,
                                -0.1,
                                1.0,
                                1e300,
                                -1e300,
                                5e-324,
                                -5e-324,
                                4.9406564584124654e-324 * 3,
                                DBL_MIN,
                                DBL_MIN / 2,
                                DBL_MAX,
                                -DBL_MAX,
                                1e-7,
                                123456.789,
                                9007199254740992.0,
                                9007199254740993.0,
                                1e15,
                                1e16,
                                1e17,
                                1e21,
                                1e22,
                                1e23,
                                0.5,
                                0.25,
                                2.0 / 3.0};
  SplitMix64 rng{12345};
  // arbitrary bit patterns: every exponent, denormals included
  for (int i = 0; i < 200000; ++i) {
    double d = bits_to_double(rng.next());
    if (std::isfinite(d)) values.push_back(d);
  }
  // "human" values: small decimal mantissas across magnitudes
  for (int i = 0; i < 50000; ++i) {
    double m = static_cast<double>(rng.next() % 1000000) / 1000.0;
    int e = static_cast<int>(rng.next() % 600) - 300;
    double d = m * std::pow(10.0, e);
    if (rng.next() & 1) d = -d;
    values.push_back(d);
  }
  // denormals specifically
  for (int i = 0; i < 20000; ++i) values.push_back(bits_to_double(rng.next() & 0x800FFFFFFFFFFFFFULL));

  std::size_t bad_roundtrip = 0, not_shortest = 0, too_long = 0;
  for (double v : values) {
    char buf[kMaxNumberChars + 1];
    std::size_t n = format_double(buf, kMaxNumberChars, v);
    buf[n] = '\0';
    if (n == 0 || n > 24) ++too_long;
    if (double_bits(std::strtod(buf, nullptr)) != double_bits(v)) {
      if (bad_roundtrip++ < 5) FAIL_CHECK("round trip failed for " << buf);
      continue;
    }
    // Fixed notation of huge integers prints exact digits (still the
    // shortest *string*); check digit minimality everywhere else.
    const bool exact_integer_digits = std::strchr(buf, 'e') == nullptr && std::fabs(v) >= 9007199254740992.0;
    if (!exact_integer_digits && sig_digits(buf) != min_sig_digits(v)) {
      if (not_shortest++ < 5) FAIL_CHECK("not shortest: " << buf << " needs " << min_sig_digits(v));
    }
  }
  CHECK(bad_roundtrip == 0);
  CHECK(not_shortest == 0);
  CHECK(too_long == 0);
}

TEST_CASE("format_float: round trips as float, shortest float form", "[csv][format]") {
  CHECK(fmtf(0.1f) == "0.1");  // not 0.10000000149011612
  CHECK(fmtf(1.0f) == "1");
  CHECK(fmtf(-0.0f) == "-0");
  CHECK(fmtf(1.0f / 3.0f) == "0.33333334");
  CHECK(fmtf(FLT_MAX) == "3.4028235e+38");
  CHECK(fmtf(std::numeric_limits<float>::denorm_min()) == "1e-45");

  SplitMix64 rng{777};
  std::size_t bad = 0, not_shortest = 0;
  for (int i = 0; i < 200000; ++i) {
    float f = bits_to_float(static_cast<std::uint32_t>(rng.next()));
    if (!std::isfinite(f)) continue;
    std::string s = fmtf(f);
    if (float_bits(std::strtof(s.c_str(), nullptr)) != float_bits(f)) {
      if (bad++ < 5) FAIL_CHECK("float round trip failed for " << s);
      continue;
    }
    const bool exact_integer_digits = s.find('e') == std::string::npos && std::fabs(f) >= 16777216.0f;
    if (!exact_integer_digits && sig_digits(s) != min_sig_digits_f(f))
      if (not_shortest++ < 5) FAIL_CHECK("float not shortest: " << s);
  }
  CHECK(bad == 0);
  CHECK(not_shortest == 0);
}

// ================================================================ CsvWriter

TEST_CASE("CsvWriter: file has exactly the expected bytes", "[csv][writer]") {
  TempDir d;
  const std::string target = d / "out.csv";
  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(target)));
  CHECK(err.empty());
  {
    CsvWriter w(out);
    w.header({"t", "x", "y"});
    w.field(0.0);
    w.field(1.5);
    w.field(-2.0);
    w.end_row();
    w.field(0.1);
    w.field(1e300);
    w.field(static_cast<std::int64_t>(-7));
    w.end_row();
    w.field(1.0f / 3.0f);
    w.field(42);
    w.field(std::numeric_limits<double>::quiet_NaN());
    w.end_row();
    w.field(std::numeric_limits<double>::infinity());
    w.field(-std::numeric_limits<double>::infinity());
    w.field(-0.0);
    w.end_row();
    w.text("a,b");
    w.text("say \"hi\"");
    w.text("plain");
    w.end_row();
    CHECK(w.rows() == 6);
    CHECK(w.good());
  }
  REQUIRE(succeeded(err, out.commit()));
  CHECK(err.empty());
  CHECK(read_file(target) ==
        "t,x,y\n"
        "0,1.5,-2\n"
        "0.1,1e+300,-7\n"
        "0.33333334,42,nan\n"
        "inf,-inf,-0\n"
        "\"a,b\",\"say \"\"hi\"\"\",plain\n");
}

TEST_CASE("CsvWriter: vector header, integer types, single column", "[csv][writer]") {
  TempDir d;
  const std::string target = d / "ints.csv";
  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(target)));
  {
    CsvWriter w(out);
    w.header(std::vector<std::string>{"i", "quoted,name", "line\nbreak"});
    w.field(std::numeric_limits<std::int64_t>::min());
    w.field(std::numeric_limits<unsigned long long>::max());
    w.field(static_cast<std::size_t>(0));
    w.end_row();
    w.field(static_cast<short>(-3));
    w.field(static_cast<unsigned char>(200));
    w.field(123456789LL);
    w.end_row();
    w.field(7L);
    w.end_row();
  }
  REQUIRE(succeeded(err, out.commit()));
  CHECK(read_file(target) ==
        "i,\"quoted,name\",\"line\nbreak\"\n"
        "-9223372036854775808,18446744073709551615,0\n"
        "-3,200,123456789\n"
        "7\n");
}

TEST_CASE("CsvWriter: rows wider than the staging buffer", "[csv][writer]") {
  TempDir d;
  const std::string target = d / "wide.csv";
  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(target)));
  std::string expected;
  {
    CsvWriter w(out);
    for (int i = 0; i < 3000; ++i) {
      w.field(i * 0.5);
      expected += (i ? "," : "") + fmt(i * 0.5);
    }
    const std::string long_text(10000, 'z');
    w.text(long_text);
    expected += "," + long_text;
    w.end_row();
    expected += "\n";
  }
  REQUIRE(succeeded(err, out.commit()));
  CHECK(read_file(target) == expected);
}

TEST_CASE("CsvWriter: large file parses back bit-exactly", "[csv][writer]") {
  TempDir d;
  const std::string target = d / "big.csv";
  SplitMix64 rng{99};
  std::vector<double> vals;
  const int rows = 100000;
  for (int i = 0; i < rows * 3; ++i) {
    double v;
    do v = bits_to_double(rng.next());
    while (!std::isfinite(v));
    vals.push_back(v);
  }
  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(target)));
  {
    CsvWriter w(out);
    w.header({"k", "a", "b", "c"});
    for (int r = 0; r < rows; ++r) {
      w.field(r);
      for (int c = 0; c < 3; ++c) w.field(vals[static_cast<std::size_t>(r * 3 + c)]);
      w.end_row();
    }
  }
  CHECK_FALSE(exists(target));
  REQUIRE(succeeded(err, out.commit()));

  const std::string s = read_file(target);
  REQUIRE(s.size() > 4 * AtomicOutput::kBufferSize);
  REQUIRE(s.compare(0, 8, "k,a,b,c\n") == 0);
  const char* p = s.c_str() + 8;
  std::size_t mismatches = 0;
  for (int r = 0; r < rows; ++r) {
    char* end = nullptr;
    long k = std::strtol(p, &end, 10);
    REQUIRE(k == r);
    REQUIRE(*end == ',');
    p = end + 1;
    for (int c = 0; c < 3; ++c) {
      double v = std::strtod(p, &end);
      if (double_bits(v) != double_bits(vals[static_cast<std::size_t>(r * 3 + c)])) ++mismatches;
      REQUIRE(*end == (c < 2 ? ',' : '\n'));
      p = end + 1;
    }
  }
  CHECK(*p == '\0');
  CHECK(mismatches == 0);
}

// ============================================================= AtomicOutput

TEST_CASE("AtomicOutput: target absent until commit, then complete", "[csv][atomic]") {
  TempDir d;
  const std::string target = d / "out.csv";
  const std::string payload = big_payload(1 << 20);  // forces many flushes
  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(target)));
  CHECK(out.is_open());
  CHECK_FALSE(out.is_stdout());
  CHECK(out.target() == target);
  const std::string temp = out.temp_path();
  REQUIRE_FALSE(temp.empty());
  // temp lives in the same directory, hidden, named after the target
  CHECK(temp.rfind(d.path + "/.out.csv.tmp.", 0) == 0);
  CHECK(temp.size() == (d.path + "/.out.csv.tmp.XXXXXX").size());
  CHECK(exists(temp));
  CHECK_FALSE(exists(target));

  for (std::size_t off = 0; off < payload.size(); off += 1000)
    REQUIRE(out.write(payload.data() + off, std::min<std::size_t>(1000, payload.size() - off)));
  CHECK_FALSE(exists(target));
  struct stat st;
  REQUIRE(::stat(temp.c_str(), &st) == 0);
  CHECK(static_cast<std::size_t>(st.st_size) >= payload.size() - AtomicOutput::kBufferSize);
  CHECK(list_dir(d.path).size() == 1);

  REQUIRE(succeeded(err, out.commit()));
  CHECK(err.empty());
  CHECK(out.committed());
  CHECK_FALSE(out.is_open());
  CHECK(out.temp_path().empty());
  CHECK_FALSE(exists(temp));
  CHECK(read_file(target) == payload);
  CHECK(list_dir(d.path) == std::vector<std::string>{"out.csv"});

  // a second commit is an error, not a crash
  CHECK_FALSE(succeeded(err, out.commit()));
  CHECK_FALSE(err.empty());
}

TEST_CASE("AtomicOutput: with OpenOptions::fsync the same write-then-rename", "[csv][atomic]") {
  TempDir d;
  const std::string target = d / "out.csv";
  write_file(target, "old\n");
  const std::string payload = big_payload(1 << 18);
  for (const bool sync : {false, true}) {
    wmr::io::OpenOptions o;
    o.fsync = sync;
    AtomicOutput out;
    std::string err;
    REQUIRE(succeeded(err, out.open(target, o)));
    REQUIRE(out.write(payload));
    CHECK(read_file(target) != payload);  // the old file until the rename
    REQUIRE(succeeded(err, out.commit()));
    CHECK(read_file(target) == payload);
    CHECK(list_dir(d.path) == std::vector<std::string>{"out.csv"});
    write_file(target, "old\n");
  }
}

TEST_CASE("AtomicOutput: large single writes bypass the buffer correctly", "[csv][atomic]") {
  TempDir d;
  const std::string target = d / "x.bin";
  const std::string a = big_payload(100), b = big_payload(300000), c = big_payload(65536);
  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(target)));
  REQUIRE(out.write(a));
  REQUIRE(out.write(b));
  REQUIRE(out.write(c));
  REQUIRE(out.write(a));
  REQUIRE(out.write(nullptr, 0));
  REQUIRE(succeeded(err, out.commit()));
  CHECK(read_file(target) == a + b + c + a);
}

TEST_CASE("AtomicOutput: existing target survives until commit", "[csv][atomic]") {
  TempDir d;
  const std::string target = d / "out.csv";
  write_file(target, "old content\n");
  const std::string payload = big_payload(300000);

  SECTION("destroyed without commit (failed run)") {
    std::string temp;
    {
      AtomicOutput out;
      std::string err;
      REQUIRE(succeeded(err, out.open(target)));
      temp = out.temp_path();
      REQUIRE(out.write(payload));
      CHECK(read_file(target) == "old content\n");
    }
    CHECK(read_file(target) == "old content\n");
    CHECK_FALSE(exists(temp));
    CHECK(list_dir(d.path) == std::vector<std::string>{"out.csv"});
  }
  SECTION("CsvWriter destroyed, output aborted") {
    AtomicOutput out;
    std::string err;
    REQUIRE(succeeded(err, out.open(target)));
    {
      CsvWriter w(out);
      w.header({"a", "b"});
      for (int i = 0; i < 50000; ++i) {
        w.field(i);
        w.field(i * 0.25);
        w.end_row();
      }
    }
    CHECK(read_file(target) == "old content\n");
    out.abort();
    CHECK(read_file(target) == "old content\n");
    CHECK(list_dir(d.path) == std::vector<std::string>{"out.csv"});
  }
  SECTION("commit replaces it") {
    AtomicOutput out;
    std::string err;
    REQUIRE(succeeded(err, out.open(target)));
    REQUIRE(out.write(payload));
    CHECK(read_file(target) == "old content\n");
    REQUIRE(succeeded(err, out.commit()));
    CHECK(read_file(target) == payload);
    CHECK(list_dir(d.path) == std::vector<std::string>{"out.csv"});
  }
}

TEST_CASE("AtomicOutput: abort removes the temp file", "[csv][atomic]") {
  TempDir d;
  const std::string target = d / "out.csv";
  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(target)));
  REQUIRE(out.write("hello\n"));
  const std::string temp = out.temp_path();
  REQUIRE(exists(temp));
  out.abort();
  CHECK_FALSE(out.is_open());
  CHECK(out.temp_path().empty());
  CHECK_FALSE(exists(temp));
  CHECK_FALSE(exists(target));
  CHECK(list_dir(d.path).empty());
  CHECK_FALSE(out.write("more"));
  CHECK_FALSE(succeeded(err, out.commit()));
  CHECK_FALSE(err.empty());
  out.abort();  // idempotent
  CHECK(list_dir(d.path).empty());
}

TEST_CASE("AtomicOutput: re-open aborts the previous output", "[csv][atomic]") {
  TempDir d;
  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(d / "first.csv")));
  REQUIRE(out.write("1\n"));
  const std::string temp1 = out.temp_path();
  REQUIRE(succeeded(err, out.open(d / "second.csv")));
  CHECK_FALSE(exists(temp1));
  REQUIRE(out.write("2\n"));
  REQUIRE(succeeded(err, out.commit()));
  CHECK(list_dir(d.path) == std::vector<std::string>{"second.csv"});
  CHECK(read_file(d / "second.csv") == "2\n");
}

TEST_CASE("AtomicOutput: move construction and assignment", "[csv][atomic]") {
  TempDir d;
  std::string err;
  AtomicOutput a;
  REQUIRE(succeeded(err, a.open(d / "a.csv")));
  REQUIRE(a.write("hello\n"));
  const std::string temp_a = a.temp_path();

  AtomicOutput b(std::move(a));
  CHECK_FALSE(a.is_open());
  CHECK(a.temp_path().empty());
  CHECK(b.temp_path() == temp_a);
  REQUIRE(b.write("world\n"));

  AtomicOutput c;
  REQUIRE(succeeded(err, c.open(d / "c.csv")));
  const std::string temp_c = c.temp_path();
  c = std::move(b);  // c's own temp file is discarded
  CHECK_FALSE(exists(temp_c));
  CHECK(exists(temp_a));
  a.abort();  // moved-from: harmless, must not delete c's file
  CHECK(exists(temp_a));
  REQUIRE(succeeded(err, c.commit()));
  CHECK(read_file(d / "a.csv") == "hello\nworld\n");
  CHECK(list_dir(d.path) == std::vector<std::string>{"a.csv"});
}

TEST_CASE("AtomicOutput: many simultaneous outputs", "[csv][atomic]") {
  TempDir d;
  std::vector<AtomicOutput> outs(50);  // more than the signal registry holds
  std::string err;
  for (std::size_t i = 0; i < outs.size(); ++i) {
    REQUIRE(succeeded(err, outs[i].open(d / ("f" + std::to_string(i) + ".csv"))));
    REQUIRE(outs[i].write(std::to_string(i) + "\n"));
  }
  CHECK(list_dir(d.path).size() == outs.size());
  for (std::size_t i = 0; i < outs.size(); ++i) REQUIRE(succeeded(err, outs[i].commit()));
  auto names = list_dir(d.path);
  CHECK(names.size() == outs.size());
  for (const auto& n : names) CHECK(n[0] != '.');
  CHECK(read_file(d / "f37.csv") == "37\n");
}

TEST_CASE("AtomicOutput: relative target in the current directory", "[csv][atomic]") {
  TempDir d;
  char old_cwd[4096];
  REQUIRE(::getcwd(old_cwd, sizeof old_cwd) != nullptr);
  REQUIRE(::chdir(d.path.c_str()) == 0);
  struct Back {
    const char* p;
    ~Back() { (void)!::chdir(p); }
  } back{old_cwd};

  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open("rel.csv")));
  CHECK(out.temp_path().rfind(".rel.csv.tmp.", 0) == 0);
  REQUIRE(out.write("r\n"));
  REQUIRE(succeeded(err, out.commit()));
  CHECK(read_file(d / "rel.csv") == "r\n");
  CHECK(list_dir(d.path) == std::vector<std::string>{"rel.csv"});
}

TEST_CASE("AtomicOutput: very long file name", "[csv][atomic]") {
  TempDir d;
  const std::string name = std::string(250, 'n') + ".csv";  // 254 chars, NAME_MAX is 255
  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(d / name)));
  REQUIRE(out.write("x\n"));
  REQUIRE(succeeded(err, out.commit()));
  CHECK(list_dir(d.path) == std::vector<std::string>{name});
}

TEST_CASE("AtomicOutput: file gets 0666 & ~umask, not 0600", "[csv][atomic]") {
  TempDir d;
  auto mode_with_umask = [&](mode_t mask, const std::string& name) -> mode_t {
    const mode_t old = ::umask(mask);
    AtomicOutput out;
    std::string err;
    const bool ok = succeeded(err, out.open(d / name));
    ::umask(old);
    REQUIRE(ok);
    REQUIRE(out.write("m\n"));
    REQUIRE(succeeded(err, out.commit()));
    struct stat st;
    REQUIRE(::stat((d / name).c_str(), &st) == 0);
    return st.st_mode & 07777;
  };
  CHECK(mode_with_umask(002, "a.csv") == 0664);
  CHECK(mode_with_umask(022, "b.csv") == 0644);
  CHECK(mode_with_umask(027, "c.csv") == 0640);
  CHECK(mode_with_umask(0, "d.csv") == 0666);
}

// ================================================================== errors

TEST_CASE("AtomicOutput: missing directory", "[csv][errors]") {
  TempDir d;
  const std::string dir = d / "nope";
  const std::string target = dir + "/x.csv";
  AtomicOutput out;
  std::string err;
  REQUIRE_FALSE(succeeded(err, out.open(target)));
  INFO(err);
  CHECK(err == "cannot write '" + target + "': directory '" + dir + "' does not exist");
  CHECK_FALSE(out.is_open());
  CHECK(list_dir(d.path).empty());
  // and writes/commits on the failed output fail cleanly
  CHECK_FALSE(out.write("x"));
  CHECK_FALSE(succeeded(err, out.commit()));

  REQUIRE_FALSE(succeeded(err, out.open(d / "a/b/c.csv")));
  CHECK(contains(err, "'" + d / "a/b" + "' does not exist"));
}

TEST_CASE("AtomicOutput: a regular file used as directory", "[csv][errors]") {
  TempDir d;
  const std::string file = d / "somefile.txt";
  write_file(file, "keep\n");
  AtomicOutput out;
  std::string err;
  REQUIRE_FALSE(succeeded(err, out.open(file + "/x.csv")));
  INFO(err);
  CHECK(contains(err, "cannot write '" + file + "/x.csv'"));
  CHECK(contains(err, "'" + file + "' is not a directory"));
  CHECK(err.find('\n') == std::string::npos);

  REQUIRE_FALSE(succeeded(err, out.open(file + "/deeper/x.csv")));
  CHECK(contains(err, "Not a directory"));

  CHECK(read_file(file) == "keep\n");
  CHECK(list_dir(d.path) == std::vector<std::string>{"somefile.txt"});
}

TEST_CASE("AtomicOutput: target that is a directory", "[csv][errors]") {
  TempDir d;
  REQUIRE(::mkdir((d / "sub").c_str(), 0755) == 0);
  AtomicOutput out;
  std::string err;
  REQUIRE_FALSE(succeeded(err, out.open(d / "sub")));
  CHECK(contains(err, "directory"));
  REQUIRE_FALSE(succeeded(err, out.open(d / "sub/")));
  CHECK(contains(err, "directory"));
  REQUIRE_FALSE(succeeded(err, out.open("")));
  CHECK_FALSE(err.empty());
  CHECK(list_dir(d.path) == std::vector<std::string>{"sub"});
  CHECK(list_dir(d / "sub").empty());
}

TEST_CASE("AtomicOutput: read-only directory", "[csv][errors]") {
  TempDir d;
  const std::string ro = d / "ro";
  REQUIRE(::mkdir(ro.c_str(), 0755) == 0);
  REQUIRE(::chmod(ro.c_str(), 0555) == 0);
  if (::access(ro.c_str(), W_OK) == 0) {
    WARN(
        "directory permissions are not enforced for this user (root?); "
        "read-only directory check skipped (see the /proc check instead)");
  } else {
    AtomicOutput out;
    std::string err;
    REQUIRE_FALSE(succeeded(err, out.open(ro + "/x.csv")));
    INFO(err);
    CHECK(err == "cannot write '" + ro + "/x.csv': directory '" + ro + "' is not writable: Permission denied");
    CHECK(list_dir(ro).empty());
  }
  ::chmod(ro.c_str(), 0755);
}

TEST_CASE("AtomicOutput: unwritable location even for root (/proc)", "[csv][errors]") {
  AtomicOutput out;
  std::string err;
  REQUIRE_FALSE(succeeded(err, out.open("/proc/wmr_csv_test_output.csv")));
  INFO(err);
  CHECK(contains(err, "cannot write '/proc/wmr_csv_test_output.csv': "));
  CHECK(contains(err, "'/proc'"));
  CHECK(err.find('\n') == std::string::npos);
  CHECK_FALSE(exists("/proc/wmr_csv_test_output.csv"));
}

TEST_CASE("AtomicOutput: write error (file size limit) fails commit, keeps target", "[csv][errors]") {
  TempDir d;
  const std::string target = d / "out.csv";
  write_file(target, "old\n");

  SignalGuard xfsz(SIGXFSZ);
  struct sigaction ign;
  std::memset(&ign, 0, sizeof ign);
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  ::sigaction(SIGXFSZ, &ign, nullptr);
  struct rlimit old_lim;
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &old_lim) == 0);
  struct LimitBack {
    rlimit l;
    ~LimitBack() { ::setrlimit(RLIMIT_FSIZE, &l); }
  } back{old_lim};
  struct rlimit lim = old_lim;
  lim.rlim_cur = 100000;
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &lim) == 0);

  AtomicOutput out;
  std::string err;
  REQUIRE(succeeded(err, out.open(target)));
  const std::string temp = out.temp_path();
  const std::string payload = big_payload(500000);
  bool all_ok = true;
  for (std::size_t off = 0; off < payload.size(); off += 4096)
    all_ok = out.write(payload.data() + off, std::min<std::size_t>(4096, payload.size() - off)) && all_ok;
  CHECK_FALSE(all_ok);
  CHECK_FALSE(out.good());
  CHECK(out.error_code() == EFBIG);
  REQUIRE_FALSE(succeeded(err, out.commit()));
  INFO(err);
  CHECK(contains(err, "cannot write '" + target + "': write failed: File too large"));
  CHECK_FALSE(exists(temp));
  CHECK(read_file(target) == "old\n");
  CHECK(list_dir(d.path) == std::vector<std::string>{"out.csv"});
}

// ================================================================== stdout

TEST_CASE("AtomicOutput: '-' writes to stdout directly", "[csv][stdout]") {
  TempDir d;
  const std::string capture = d / "stdout.txt";
  std::fflush(stdout);
  const int saved = ::dup(STDOUT_FILENO);
  REQUIRE(saved >= 0);
  const int fd = ::open(capture.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::dup2(fd, STDOUT_FILENO) == STDOUT_FILENO);
  ::close(fd);
  struct Restore {
    int saved;
    ~Restore() {
      ::dup2(saved, STDOUT_FILENO);
      ::close(saved);
    }
  };
  bool open_ok = false, commit_ok = false, temp_empty = false, is_stdout = false;
  {
    Restore restore{saved};
    AtomicOutput out;
    std::string err;
    open_ok = succeeded(err, out.open("-"));
    is_stdout = out.is_stdout();
    temp_empty = out.temp_path().empty();
    {
      CsvWriter w(out);
      w.header({"a", "b"});
      w.field(1);
      w.field(0.5);
      w.end_row();
    }
    commit_ok = succeeded(err, out.commit());
  }
  CHECK(open_ok);
  CHECK(is_stdout);
  CHECK(temp_empty);
  CHECK(commit_ok);
  CHECK(read_file(capture) == "a,b\n1,0.5\n");
  CHECK(list_dir(d.path) == std::vector<std::string>{"stdout.txt"});
  CHECK(::fcntl(STDOUT_FILENO, F_GETFD) != -1);  // stdout not closed
}

// ================================================================= signals

TEST_CASE("signals: SIGINT removes temp files, sets interrupted(), commit fails", "[csv][signal]") {
  TempDir d;
  const std::string target = d / "out.csv";
  const std::string kept = d / "kept.csv";
  write_file(kept, "old\n");
  SignalGuard g_int(SIGINT), g_term(SIGTERM);
  set_default(SIGINT);
  wmr::io::clear_interrupted();
  wmr::io::install_cleanup_on_signals();

  AtomicOutput out, out2;
  std::string err;
  REQUIRE(succeeded(err, out.open(target)));
  REQUIRE(succeeded(err, out2.open(kept)));
  REQUIRE(out.write(big_payload(200000)));
  REQUIRE(out2.write("new\n"));
  const std::string temp = out.temp_path(), temp2 = out2.temp_path();
  REQUIRE(exists(temp));
  REQUIRE(exists(temp2));
  CHECK_FALSE(wmr::io::interrupted());

  REQUIRE(::raise(SIGINT) == 0);  // handler runs synchronously; process survives

  CHECK(wmr::io::interrupted());
  CHECK_FALSE(exists(temp));
  CHECK_FALSE(exists(temp2));
  CHECK(out.write("still accepted\n"));  // the app stops at its next poll
  REQUIRE_FALSE(succeeded(err, out.commit()));
  CHECK(contains(err, "cannot write '" + target + "': interrupted"));
  REQUIRE_FALSE(succeeded(err, out2.commit()));
  CHECK_FALSE(exists(target));
  CHECK(read_file(kept) == "old\n");
  CHECK(list_dir(d.path) == std::vector<std::string>{"kept.csv"});

  // outputs opened afterwards work normally
  AtomicOutput later;
  REQUIRE(succeeded(err, later.open(target)));
  REQUIRE(later.write("ok\n"));
  REQUIRE(succeeded(err, later.commit()));
  CHECK(read_file(target) == "ok\n");
  wmr::io::clear_interrupted();
  CHECK_FALSE(wmr::io::interrupted());
}

namespace {
// Run `child` in a forked process; return its wait status.
template <class F>
int run_in_child(F child) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    child();
    ::_exit(99);  // child() should not return
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}
}  // namespace

TEST_CASE("signals: SIGTERM removes temp file and terminates by SIGTERM", "[csv][signal]") {
  TempDir d;
  const std::string target = d / "out.csv";
  write_file(target, "old\n");
  const int status = run_in_child([&] {
    set_default(SIGTERM);
    wmr::io::install_cleanup_on_signals();
    AtomicOutput out;
    std::string err;
    if (!succeeded(err, out.open(target))) ::_exit(10);
    if (!out.write(big_payload(300000))) ::_exit(11);
    ::raise(SIGTERM);
    ::_exit(12);  // not reached: default action terminates
  });
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  CHECK(read_file(target) == "old\n");
  CHECK(list_dir(d.path) == std::vector<std::string>{"out.csv"});
}

TEST_CASE("signals: second SIGINT terminates the process", "[csv][signal]") {
  TempDir d;
  const std::string target = d / "out.csv";
  const int status = run_in_child([&] {
    set_default(SIGINT);
    wmr::io::clear_interrupted();
    wmr::io::install_cleanup_on_signals();
    AtomicOutput out;
    std::string err;
    if (!succeeded(err, out.open(target))) ::_exit(10);
    out.write("x\n");
    ::raise(SIGINT);
    if (!wmr::io::interrupted()) ::_exit(13);
    ::raise(SIGINT);
    ::_exit(12);
  });
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
  CHECK(list_dir(d.path).empty());
}

TEST_CASE("signals: SIGKILL leaves at most a hidden temp file, never a partial target", "[csv][signal]") {
  TempDir d;
  const std::string target = d / "out.csv";
  write_file(target, "old\n");
  const int status = run_in_child([&] {
    wmr::io::install_cleanup_on_signals();
    AtomicOutput out;
    std::string err;
    if (!succeeded(err, out.open(target))) ::_exit(10);
    out.write(big_payload(300000));
    ::kill(::getpid(), SIGKILL);
    ::_exit(12);
  });
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);
  CHECK(read_file(target) == "old\n");
  const auto names = list_dir(d.path);
  REQUIRE(names.size() == 2);
  CHECK(names[0].rfind(".out.csv.tmp.", 0) == 0);  // documented leftover
  CHECK(names[1] == "out.csv");
}

TEST_CASE("format_double / format_float equal std::to_chars byte for byte", "[csv][format]") {
  // The fast formatter must give exactly std::to_chars' shortest form (the
  // spec's), on random bit patterns and on values of the CSV's range.
  SplitMix64 rng(0x2545F4914F6CDD1DULL);
  auto next = [&rng] { return rng.next(); };
  char a[64], b[64];
  for (int i = 0; i < 200000; ++i) {
    double v;
    const std::uint64_t bits = next();
    std::memcpy(&v, &bits, sizeof v);
    if (i % 2) v = static_cast<double>(static_cast<std::int64_t>(bits >> 20)) * 1e-9;  // CSV-like magnitudes
    if (std::isnan(v)) continue;
    const std::size_t n = wmr::io::format_double(a, sizeof a, v);
    char* e = std::to_chars(b, b + sizeof b, v).ptr;
    REQUIRE(std::string(a, n) == std::string(b, static_cast<std::size_t>(e - b)));
    const float f = static_cast<float>(v);
    if (std::isnan(f)) continue;
    const std::size_t nf = wmr::io::format_float(a, sizeof a, f);
    char* ef = std::to_chars(b, b + sizeof b, f).ptr;
    REQUIRE(std::string(a, nf) == std::string(b, static_cast<std::size_t>(ef - b)));
  }
}

TEST_CASE("CsvWriter fields are the std::to_chars bytes and read back to the same bits", "[csv][writer][format]") {
  // CsvWriter formats through format_double_in_field / format_float_in_field
  // (the whole-word stores into its row buffer), not format_double: check that
  // path too, over a string sink, field by field.
  SplitMix64 rng(0x9E3779B97F4A7C15ULL);
  std::string bytes;
  std::vector<double> doubles;
  std::vector<float> floats;
  {
    CsvWriter w(bytes);
    for (int row = 0; row < 4000; ++row) {
      for (int k = 0; k < 25; ++k) {
        const std::uint64_t bits = rng.next();
        double v = bits_to_double(bits);
        if (k % 3 == 1) v = static_cast<double>(static_cast<std::int64_t>(bits >> 20)) * 1e-9;  // CSV-like
        if (std::isnan(v)) v = 0.5;
        if (k % 5 == 4) {
          const float f = static_cast<float>(v);
          floats.push_back(std::isnan(f) ? 0.25f : f);
          w.field(floats.back());
        } else {
          doubles.push_back(v);
          w.field(v);
        }
      }
      w.end_row();
    }
  }
  std::size_t di = 0, fi = 0, pos = 0, bad = 0;
  for (int row = 0; row < 4000; ++row) {
    for (int k = 0; k < 25; ++k) {
      const std::size_t end = bytes.find(k == 24 ? '\n' : ',', pos);
      REQUIRE(end != std::string::npos);
      const std::string field = bytes.substr(pos, end - pos);
      pos = end + 1;
      char want[64];
      if (k % 5 == 4) {
        const float f = floats[fi++];
        const std::string expected(want,
                                   static_cast<std::size_t>(std::to_chars(want, want + sizeof want, f).ptr - want));
        if (field != expected || float_bits(std::strtof(field.c_str(), nullptr)) != float_bits(f))
          if (bad++ < 5) FAIL_CHECK("float field " << field << " != " << expected);
      } else {
        const double d = doubles[di++];
        const std::string expected(want,
                                   static_cast<std::size_t>(std::to_chars(want, want + sizeof want, d).ptr - want));
        if (field != expected || double_bits(std::strtod(field.c_str(), nullptr)) != double_bits(d))
          if (bad++ < 5) FAIL_CHECK("double field " << field << " != " << expected);
      }
    }
  }
  CHECK(pos == bytes.size());
  CHECK(bad == 0);
}
