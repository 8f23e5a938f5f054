// The URDF loader's API (see loader.hpp; the rules are docs/URDF.md): the
// checks of the text (preparse.cpp), urdfdom's parse, the interpretation
// (interpret.cpp), and the one place where a Failure becomes the Error.
#include "wmr/urdf/loader.hpp"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "wmr/urdf/interpret.hpp"
#include "wmr/urdf/messages.hpp"
#include "wmr/urdf/preparse.hpp"

namespace wmr::urdf {
namespace {

using namespace detail;

constexpr std::size_t kMaxWarnings = 10;

// Occurrences of the first `shown` distinct warnings.
std::size_t shown_total(std::size_t shown, const std::vector<std::string>& distinct,
                        std::map<std::string, std::size_t>& count) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < shown && i < distinct.size(); ++i) n += count[distinct[i]];
  return n;
}

// ---------------------------------------------------------------- urdfdom pass

// Collects console_bridge errors instead of printing them. It is allocated once
// and never freed, so console_bridge never holds a dangling handler.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  std::vector<std::string> errors;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    try {
      errors.push_back(text);
    } catch (...) {
    }
  }
};

::urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& text, std::vector<std::string>& errors) {
  static std::mutex mutex;
  static CaptureHandler* const capture = new CaptureHandler;
  std::lock_guard<std::mutex> lock(mutex);
  capture->errors.clear();
  console_bridge::OutputHandler* const previous = console_bridge::getOutputHandler();
  const console_bridge::LogLevel previous_level = console_bridge::getLogLevel();
  console_bridge::useOutputHandler(capture);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  ::urdf::ModelInterfaceSharedPtr model;
  try {
    model = ::urdf::parseURDF(text);
  } catch (const std::exception& e) {
    model.reset();
    capture->errors.push_back(e.what());
  } catch (...) {
    model.reset();
    capture->errors.push_back("unknown exception in urdfdom");
  }
  console_bridge::useOutputHandler(previous);
  console_bridge::setLogLevel(previous_level);
  errors.swap(capture->errors);
  capture->errors.clear();
  return model;
}

// A warning, like an error, names the file it is about. A flood (one warning
// per collision of 100k links) is cut: a repeated warning is given once with
// its count, and after kMaxWarnings distinct ones a last line says how many
// more there were.
std::vector<std::string> bounded_warnings(const std::vector<std::string>& in, const std::string& source_name) {
  std::vector<std::string> distinct;
  std::map<std::string, std::size_t> count;
  for (const std::string& w : in)
    if (count[w]++ == 0) distinct.push_back(w);
  std::vector<std::string> out;
  for (const std::string& w : distinct) {
    if (out.size() == kMaxWarnings) {
      out.push_back(one_line(source_name + ": and " +
                             std::to_string(in.size() - shown_total(out.size(), distinct, count)) + " more warnings"));
      break;
    }
    const std::size_t n = count[w];
    out.push_back(one_line(source_name + ": " + w + (n > 1 ? " (" + std::to_string(n) + " times)" : "")));
  }
  return out;
}

UrdfRobot load(const std::string& input, const std::string& source_name, const UrdfLoadOptions& options) {
  const PreparsedText text = preparse(input);
  check_xml(text);

  std::vector<std::string> errors;
  const ::urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(text.text, errors);
  if (!errors.empty() || !model) {
    std::string msg = "urdfdom rejected the URDF: ";
    std::vector<std::string> seen;
    for (const std::string& e : errors) {
      const std::string line = one_line(e);
      if (line.empty() || std::find(seen.begin(), seen.end(), line) != seen.end()) continue;
      if (seen.size() == 3) {
        msg += "; ...";
        break;
      }
      msg += (seen.empty() ? "" : "; ") + line;
      seen.push_back(line);
    }
    if (seen.empty()) msg += "parse failed";
    fail(msg);
  }
  check_finite_model(*model);
  UrdfRobot robot = interpret(*model, options);
  robot.warnings = bounded_warnings(robot.warnings, source_name);
  return robot;
}

// The Error for a failure: one line, prefixed with the source name. If even
// that cannot be built (no memory), an Error without a message would read as
// success: a short fixed text (no allocation: it fits std::string's own
// buffer) says what happened instead.
Error failure(const std::string& source, const std::string& what) noexcept {
  try {
    return Error(one_line(source + ": " + what));
  } catch (...) {
    return Error("out of memory");
  }
}

template <class F>
Result<UrdfRobot> guarded(const std::string& source, F&& f) noexcept {
  try {
    return f();
  } catch (const Failure& e) {
    return failure(source, e.what);
  } catch (const std::exception& e) {
    return failure(source, std::string("internal error: ") + e.what());
  } catch (...) {
    return failure(source, "internal error");
  }
}

}  // namespace

Result<UrdfRobot> load_urdf_string(const std::string& xml, const std::string& source_name,
                                   const UrdfLoadOptions& options) noexcept {
  return guarded(source_name, [&] { return load(xml, source_name, options); });
}

Result<UrdfRobot> load_urdf_file(const std::string& path, const UrdfLoadOptions& options) noexcept {
  const std::string name = path.empty() ? "<empty path>" : path;
  return guarded(name, [&] { return load(read_urdf_file(path), name, options); });
}

}  // namespace wmr::urdf
