// See path_file.hpp.
#include "wmr/tools/path_file.hpp"

#include <sys/stat.h>

#include "wmr/io/number_read.hpp"
#include "wmr/tools/options.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <string_view>

namespace wmr {
namespace {

bool number(std::string_view s, double& v) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return io::read_double(s, v) == io::NumberText::Ok;
}

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t c = line.find(',', start);
    out.push_back(line.substr(start, c == std::string_view::npos ? std::string_view::npos : c - start));
    if (c == std::string_view::npos) return out;
    start = c + 1;
  }
}

std::string trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '"')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '"')) s.remove_suffix(1);
  return std::string(s);
}

}  // namespace

Result<PathSamples> read_path_csv(const std::string& path) {
  const std::string where = "--traj file:" + path;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return Error(where + ": no such file");
  if (!S_ISREG(st.st_mode)) return Error(where + ": not a regular file");
  if (static_cast<std::size_t>(st.st_size) > kPathMaxBytes)
    return Error(where + ": larger than " + std::to_string(kPathMaxBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error(where + ": cannot be read");
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad() || static_cast<std::size_t>(in.gcount()) != text.size()) return Error(where + ": read failed");
  return read_path_text(text, path);
}

Result<PathSamples> read_path_text(std::string_view text, const std::string& path) {
  const std::string where = "--traj file:" + path;
  if (text.size() > kPathMaxBytes)
    return Error(where + ": larger than " + std::to_string(kPathMaxBytes >> 20) + " MiB");
  PathSamples s;
  int col_t = -1, col_x = -1, col_y = -1, col_v = -1, col_h = -1;
  bool have_header = false;
  std::string time_like;
  std::size_t ncols = 0, lineno = 0;
  std::string line;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t nl = text.find('\n', pos);
    line.assign(text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos));
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lineno == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
    const std::string at = path + ":" + std::to_string(lineno) + ": ";
    if (line.find('\0') != std::string::npos) return Error(at + "a NUL byte (not a text file)");
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string_view> f = fields(line);
    if (!have_header) {  // the header
      for (std::size_t i = 0; i < f.size(); ++i) {
        const std::string name = trimmed(f[i]);
        for (std::size_t j = 0; j < i; ++j)  // a column named twice: which one is meant is unclear
          if ((name == "t" || name == "x" || name == "y" || name == "speed" || name == "heading") &&
              trimmed(f[j]) == name)
            return Error(at + "the column '" + name + "' is named twice in the header");
        if (name == "t") col_t = static_cast<int>(i);
        if (name == "x") col_x = static_cast<int>(i);
        if (name == "y") col_y = static_cast<int>(i);
        if (name == "speed") col_v = static_cast<int>(i);
        if (name == "time" || name == "Time" || name == "TIME" || name == "timestamp" || name == "stamp" ||
            name == "t_s" || name == "sec" || name == "seconds")
          time_like = name;
        if (name == "heading") col_h = static_cast<int>(i);
      }
      if (col_x < 0 || col_y < 0)
        return Error(at +
                     "the first line must be a header naming the columns t, x and y (samples in time) or x "
                     "and y (waypoints, timed by --path-speed and --path-accel)");
      s.waypoints = col_t < 0;
      if (s.waypoints && !time_like.empty())  // a time column under another name: not waypoints by mistake
        return Error(at + "a column '" + time_like +
                     "' but no 't': name it t for samples in time, or drop it for "
                     "waypoints (x, y without time)");
      have_header = true;
      if (!s.waypoints && col_v >= 0) return Error(at + "a speed column with t: the times already give the speed");
      if (!s.waypoints && col_h >= 0)
        return Error(at +
                     "a heading column with t: the samples already give the direction (a heading is read with "
                     "waypoints: x, y[, heading][, speed])");
      ncols = f.size();
      continue;
    }
    if (f.size() != ncols)
      return Error(at + std::to_string(f.size()) + " fields, the header has " + std::to_string(ncols));
    if (s.waypoints) {  // x, y[, heading][, speed]: checked here, timed by time_waypoints (waypoints.hpp)
      double w[4] = {0, 0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
      const int wc[4] = {col_x, col_y, col_v, col_h};
      const char* wn[4] = {"x", "y", "speed", "heading"};
      for (int k = 0; k < 4; ++k) {
        if (wc[k] < 0) continue;
        const std::string_view text = f[static_cast<std::size_t>(wc[k])];
        if (k >= 2 && trimmed(text).empty()) continue;  // no speed or heading asked at this waypoint
        if (!number(text, w[k]) || !std::isfinite(w[k]) || std::fabs(w[k]) > 1e6)
          return Error(at + wn[k] + " '" + std::string(text.substr(0, 40)) + "' is not a finite number within 1e6");
      }
      if (col_v >= 0 && !std::isnan(w[2]) && !(w[2] > 0 && w[2] <= kPathMaxSpeed))
        return Error(at + "speed " + options::number_text(w[2]) + " must be positive and at most 50 m/s");
      if (!s.x.empty() && std::hypot(w[0] - s.x.back(), w[1] - s.y.back()) < kWaypointMinGap)
        return Error(at + "the same point as the waypoint before it (closer than 1e-6 m): remove the duplicate");
      if (s.x.size() >= 2) {  // a turn back the smoothing cannot round (C2)
        const double ax = s.x.back() - s.x[s.x.size() - 2], ay = s.y.back() - s.y[s.y.size() - 2];
        const double bx = w[0] - s.x.back(), by = w[1] - s.y.back();
        const double turn = std::atan2(std::fabs(ax * by - ay * bx), ax * bx + ay * by);
        if (turn > kWaypointMaxTurn)
          return Error(at + "the path turns back by " +
                       options::number_text(std::round(turn * 1800 / 3.14159265358979323846) / 10) +
                       " degrees at the waypoint before (more than 175): no smooth path through it; add a waypoint "
                       "to round the turn");
      }
      if (!s.x.empty()) {  // a heading at either end of this chord that points back along it
        const double cx = w[0] - s.x.back(), cy = w[1] - s.y.back();
        const double ends[2] = {s.heading.back(), w[3]};
        for (int e = 0; e < 2; ++e)
          if (!std::isnan(ends[e]) && std::cos(ends[e]) * cx + std::sin(ends[e]) * cy < 0)
            return Error(
                at + "the heading " + options::number_text(ends[e]) + " rad " +
                (e == 0 ? "at the waypoint before points away from this one" : "points back to the waypoint before") +
                " (more than 90 degrees from the direction between them): the path would loop; the "
                "heading is the direction of travel, in radians from the x axis");
      }
      if (s.x.size() >= kPathMaxRows) return Error(at + "more than " + std::to_string(kPathMaxRows) + " waypoints");
      s.x.push_back(w[0]);
      s.y.push_back(w[1]);
      s.speed.push_back(w[2]);
      s.heading.push_back(w[3]);
      continue;
    }
    double v[3];
    const int cols[3] = {col_t, col_x, col_y};
    const char* names[3] = {"t", "x", "y"};
    for (int k = 0; k < 3; ++k) {
      const std::string_view text = f[static_cast<std::size_t>(cols[k])];
      if (!number(text, v[k]) || !std::isfinite(v[k]) || std::fabs(v[k]) > 1e6)
        return Error(at + names[k] + " '" + std::string(text.substr(0, 40)) + "' is not a finite number within 1e6");
    }
    if (!s.t.empty() && !(v[0] > s.t.back()))
      return Error(at + "t = " + trimmed(f[static_cast<std::size_t>(col_t)]) +
                   " does not increase (t must be strictly increasing)");
    if (s.t.size() >= kPathMaxRows) return Error(at + "more than " + std::to_string(kPathMaxRows) + " samples");
    if (!s.t.empty()) {
      const double dt = v[0] - s.t.back();
      if (dt < kPathMinSpacing)
        return Error(at + "t = " + trimmed(f[static_cast<std::size_t>(col_t)]) + " is " + options::number_text(dt) +
                     " s after the previous sample: closer than 1e-06 s (is t in seconds?)");
      const double speed = std::hypot(v[1] - s.x.back(), v[2] - s.y.back()) / dt;
      if (speed > kPathMaxSpeed)
        return Error(at + "the path moves at " + options::number_text(std::round(speed * 1e3) / 1e3) +
                     " m/s from the previous sample: faster than 50 m/s, which no wheeled robot here goes (are x, y "
                     "in metres and t in seconds?)");
      if (speed > s.peak_speed) {
        s.peak_speed = speed;
        s.peak_line = lineno;
      }
      // The acceleration between this segment and the one before (over their mean duration).
      if (s.t.size() >= 2) {
        const std::size_t k = s.t.size() - 1;
        const double dt0 = s.t[k] - s.t[k - 1];
        const double ax = (v[1] - s.x[k]) / dt - (s.x[k] - s.x[k - 1]) / dt0;
        const double ay = (v[2] - s.y[k]) / dt - (s.y[k] - s.y[k - 1]) / dt0;
        const double accel = std::hypot(ax, ay) / (0.5 * (dt + dt0));
        if (accel > kPathMaxAccel)
          return Error(at + "the path accelerates at " + options::number_text(std::round(accel)) +
                       " m/s^2 at the sample before: more than 1000 m/s^2 (100 g), which no wheeled robot here "
                       "does (a jump in the path, or t not in seconds?)");
      }
    }
    s.t.push_back(v[0]);
    s.x.push_back(v[1]);
    s.y.push_back(v[2]);
  }
  if (!have_header)
    return Error(where + ": empty (a header naming t, x and y, then at least " + std::to_string(kPathMinRows) +
                 " samples; or x and y, then at least 2 waypoints)");
  if (s.waypoints) {
    if (s.x.size() < kWaypointMinRows)
      return Error(where + ": " + std::to_string(s.x.size()) + " waypoint" + (s.x.size() == 1 ? "" : "s") +
                   ", too few (at least 2)");
    return s;
  }
  if (s.t.size() < kPathMinRows)
    return Error(where + ": " + std::to_string(s.t.size()) + " samples, too short (at least " +
                 std::to_string(kPathMinRows) + ")");
  return s;
}

namespace {
struct InMemory {
  std::mutex mu;
  std::map<std::string, std::shared_ptr<const PathSamples>> by_name;
  std::map<std::string, std::string> name_of_text;
  std::vector<std::string> order;  // oldest first
  unsigned long long next = 1;
};
InMemory& in_memory() {
  static InMemory m;
  return m;
}
}  // namespace

Result<std::string> register_path_text(const std::string& text, const std::string& label) {
  InMemory& m = in_memory();
  {
    std::lock_guard<std::mutex> lock(m.mu);
    if (const auto it = m.name_of_text.find(text); it != m.name_of_text.end()) return it->second;
  }
  Result<PathSamples> r = read_path_text(text, label);
  if (!r.ok()) return r.error();
  std::lock_guard<std::mutex> lock(m.mu);
  const std::string name = "<array " + std::to_string(m.next++) + ">";
  m.by_name.emplace(name, std::make_shared<const PathSamples>(std::move(r).value()));
  m.name_of_text.emplace(text, name);
  m.order.push_back(name);
  if (m.order.size() > 64) {  // bounded: a long session passing many arrays
    const std::string old = m.order.front();
    m.order.erase(m.order.begin());
    m.by_name.erase(old);
    for (auto it = m.name_of_text.begin(); it != m.name_of_text.end(); ++it)
      if (it->second == old) {
        m.name_of_text.erase(it);
        break;
      }
  }
  return name;
}

Result<std::shared_ptr<const PathSamples>> load_path_cached(const std::string& path) {
  if (path.rfind("<array ", 0) == 0) {
    InMemory& m = in_memory();
    std::lock_guard<std::mutex> lock(m.mu);
    if (const auto it = m.by_name.find(path); it != m.by_name.end()) return it->second;
    return Error("--traj file:" + path + ": no such array (more than 64 arrays were given since)");
  }
  // Kept while the file is the one read: the same device, inode, size and
  // modification time (a rewritten or replaced file, or a relative name after
  // a chdir, is read again; issue 26 J).
  struct Entry {
    dev_t dev;
    ino_t ino;
    off_t size;
    long long mtime_ns;
    std::shared_ptr<const PathSamples> samples;
  };
  static std::mutex mu;
  static std::map<std::string, Entry> cache;
  struct stat st {};
  const bool known = ::stat(path.c_str(), &st) == 0;
  const long long mtime_ns = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
  std::lock_guard<std::mutex> lock(mu);
  const auto it = cache.find(path);
  if (known && it != cache.end() && it->second.dev == st.st_dev && it->second.ino == st.st_ino &&
      it->second.size == st.st_size && it->second.mtime_ns == mtime_ns)
    return it->second.samples;
  Result<PathSamples> r = read_path_csv(path);
  if (!r.ok()) return r.error();
  auto p = std::make_shared<const PathSamples>(std::move(r).value());
  if (known) cache[path] = Entry{st.st_dev, st.st_ino, st.st_size, mtime_ns, p};
  if (cache.size() > 1024) cache.clear();  // bounded: a long-lived Python session naming many files
  return p;
}

}  // namespace wmr
