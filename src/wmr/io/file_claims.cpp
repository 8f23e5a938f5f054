// See file_claims.hpp.
#include "wmr/io/file_claims.hpp"

#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <memory>

namespace wmr::io {
namespace {

FileId of_stat(const struct stat& st) {
  FileId id;
  id.exists = true;
  id.dev = static_cast<unsigned long long>(st.st_dev);
  id.ino = static_cast<unsigned long long>(st.st_ino);
  id.null_device = S_ISCHR(st.st_mode) && major(st.st_rdev) == 1 && minor(st.st_rdev) == 3;
  return id;
}

std::string resolved(const std::string& path) {
  std::unique_ptr<char, decltype(&::free)> r(::realpath(path.c_str(), nullptr), &::free);
  return r ? std::string(r.get()) : std::string();
}

}  // namespace

FileId identify(const std::string& path, bool output) {
  struct stat st {};
  if (path == "-") {
    if (::fstat(output ? 1 : 0, &st) == 0) return of_stat(st);
    FileId id;
    id.path = output ? "<standard output>" : "<standard input>";
    return id;
  }
  if (::stat(path.c_str(), &st) == 0) return of_stat(st);
  // A link to a file not yet there is that file (each hop relative to the
  // link's folder; a loop is left as it is: opening it fails).
  std::string p = path;
  for (int hop = 0; hop < 40 && ::lstat(p.c_str(), &st) == 0 && S_ISLNK(st.st_mode); ++hop) {
    std::string target(static_cast<std::size_t>(PATH_MAX), '\0');
    const ssize_t n = ::readlink(p.c_str(), &target[0], target.size());
    if (n <= 0 || static_cast<std::size_t>(n) >= target.size()) break;
    target.resize(static_cast<std::size_t>(n));
    const std::size_t cut = p.find_last_of('/');
    p = target[0] == '/' || cut == std::string::npos ? target : p.substr(0, cut + 1) + target;
  }
  FileId id;
  // Not there yet: the folder's real path and the name.
  const std::size_t slash = p.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : p.substr(0, slash));
  const std::string name = slash == std::string::npos ? p : p.substr(slash + 1);
  const std::string real_dir = resolved(dir);
  id.path = real_dir.empty() ? p : real_dir + (real_dir == "/" ? "" : "/") + name;
  return id;
}

bool same(const FileId& a, const FileId& b) noexcept {
  if (a.exists != b.exists) return false;
  if (a.exists) return a.dev == b.dev && a.ino == b.ino && !(a.null_device && b.null_device);
  return a.path == b.path;
}

void FileClaims::input(const std::string& path, const std::string& what) {
  if (path.empty()) return;
  FileId id = identify(path, false);
  if (!id.exists) return;
  claims_.push_back({std::move(id), path, what, false});
}

Error FileClaims::output(const std::string& path, const std::string& what) {
  if (path.empty()) return {};
  FileId id = identify(path, true);
  for (const Claim& c : claims_) {
    if (!same(id, c.id)) continue;
    if (c.output)
      return Error(what + " '" + path + "' and " + c.what + " '" + c.path +
                   "' are the same file: choose another for one of them");
    return Error(what + ": cannot write '" + path + "': it is " + c.what + "; choose another output file");
  }
  claims_.push_back({std::move(id), path, what, true});
  return {};
}

}  // namespace wmr::io
