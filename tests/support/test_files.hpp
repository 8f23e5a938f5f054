// Scratch files for the tests that write them (test_csv, test_batch): a
// temporary directory removed with everything in it, and whole-file reads.
#pragma once

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include <stdlib.h>
#include <sys/stat.h>

namespace wmr_test {

struct TempDir {
  std::string path;
  TempDir() {
    char t[] = "/tmp/wmr_test.XXXXXX";
    char* p = ::mkdtemp(t);
    REQUIRE(p != nullptr);
    path = p;
  }
  ~TempDir() {
    std::error_code ec;
    // restore permissions of anything a test made read-only, then remove
    for (auto it = std::filesystem::recursive_directory_iterator(path, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
      if (it->is_directory(ec)) ::chmod(it->path().c_str(), 0700);
    ::chmod(path.c_str(), 0700);
    std::filesystem::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return path + "/" + name; }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

/// The whole file (binary); REQUIREs that it opens.
inline std::string read_file(const std::string& p) {
  std::FILE* f = std::fopen(p.c_str(), "rb");
  REQUIRE(f != nullptr);
  std::string s;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  std::fclose(f);
  return s;
}

}  // namespace wmr_test
