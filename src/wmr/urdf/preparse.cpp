// The URDF loader's checks of the text before urdfdom sees it (see preparse.hpp).
#include "wmr/urdf/preparse.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <tinyxml.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>
#include <system_error>
#include <vector>

#include "wmr/urdf/messages.hpp"

namespace wmr::urdf::detail {
namespace {

std::size_t invalid_utf8_at(const std::string& s, std::size_t& length_expected) {
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;  // no overlong 3-byte forms
      if (c == 0xED) hi = 0x9F;  // no UTF-16 surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;  // no overlong 4-byte forms
      if (c == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
    }
    length_expected = len;
    if (len == 0 || i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const unsigned char b = static_cast<unsigned char>(s[i + k]);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return i;
    }
    i += len;
  }
  return std::string::npos;
}

bool non_finite_token(const std::string& tok) {
  std::string t;
  for (char c : tok) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::size_t k = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
  if (t.compare(k, 3, "nan") == 0 || t.compare(k, 3, "inf") == 0) return true;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(tok.c_str(), &end);
  return end != tok.c_str() && *end == '\0' && !std::isfinite(v);
}

// "link 'x'" / "joint 'y'" of the nearest enclosing <link>/<joint>, or "".
std::string owner_of(const TiXmlElement* e) {
  for (const TiXmlNode* n = e; n != nullptr; n = n->Parent()) {
    const TiXmlElement* el = n->ToElement();
    if (el == nullptr) continue;
    const std::string tag = el->ValueStr();
    if (tag == "link" || tag == "joint") {
      const char* name = el->Attribute("name");
      return tag + " " + squote(name ? name : "?");
    }
  }
  return "";
}

void check_finite_attributes_of(const TiXmlElement* e) {
  static const std::map<std::string, std::vector<std::string>> numeric = {
      {"origin", {"xyz", "rpy"}},
      {"axis", {"xyz"}},
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"cylinder", {"radius", "length"}},
      {"sphere", {"radius"}},
      {"box", {"size"}},
      {"mesh", {"scale"}},
  };
  const auto it = numeric.find(e->ValueStr());
  if (it == numeric.end()) return;
  for (const std::string& attr : it->second) {
    const char* value = e->Attribute(attr.c_str());
    if (value == nullptr) continue;
    std::istringstream tokens{std::string(value)};
    std::string tok;
    while (tokens >> tok) {
      if (!non_finite_token(tok)) continue;
      // Element path below the enclosing <link>/<joint>, e.g. <collision><geometry><cylinder radius>.
      std::string where = "<" + e->ValueStr() + " " + attr + ">";
      for (const TiXmlNode* n = e->Parent(); n != nullptr && n->ToElement() != nullptr; n = n->Parent()) {
        const std::string tag = n->ToElement()->ValueStr();
        if (tag == "link" || tag == "joint" || tag == "robot") break;
        where = "<" + tag + ">" + where;
      }
      const std::string owner = owner_of(e);
      fail("non-finite number " + squote(tok) + " (NaN/Inf) in " + where + (owner.empty() ? "" : " of " + owner) +
           " on line " + std::to_string(e->Row()));
    }
  }
}

// Every element below (and including) `root`, in document order, without
// recursion (the depth is bounded by check_xml_bounds, but a loop needs no bound).
void check_finite_attributes(const TiXmlElement* root) {
  const TiXmlElement* e = root;
  while (e != nullptr) {
    check_finite_attributes_of(e);
    if (const TiXmlElement* child = e->FirstChildElement()) {
      e = child;
      continue;
    }
    while (e != nullptr && e != root && e->NextSiblingElement() == nullptr) {
      const TiXmlNode* p = e->Parent();
      e = p ? p->ToElement() : nullptr;
    }
    if (e == nullptr || e == root) break;
    e = e->NextSiblingElement();
  }
}

std::string attr_of(const TiXmlElement* e, const char* name) {
  const char* v = e ? e->Attribute(name) : nullptr;
  return v ? v : "";
}

std::string name_list(const std::vector<std::string>& names, std::size_t max = 5) {
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < max; ++i) s += (i ? ", " : "") + squote(names[i]);
  if (names.size() > max) s += " and " + std::to_string(names.size() - max) + " more";
  return s;
}

// The links and joints of <robot> must form one tree: every joint's parent and
// child is a <link>, no link is the child of two joints, no joint connects a
// link to itself, exactly one root, and every link is reachable from it (a
// detached cycle of joints would carry mass the model silently drops).
// Missing names and duplicate links are left to urdfdom (its messages say so).
void check_tree(const TiXmlElement* robot) {
  std::map<std::string, int> link_line;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    if (const char* n = l->Attribute("name")) link_line.emplace(n, l->Row());
  struct J {
    std::string name, parent, child;
    int line;
  };
  std::vector<J> joints;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    J x{attr_of(j, "name"), attr_of(j->FirstChildElement("parent"), "link"),
        attr_of(j->FirstChildElement("child"), "link"), j->Row()};
    if (x.name.empty() || x.parent.empty() || x.child.empty()) continue;  // urdfdom's error
    joints.push_back(std::move(x));
  }
  std::map<std::string, std::string> parent_joint;           // child link -> joint
  std::map<std::string, std::vector<std::string>> children;  // parent link -> child links
  for (const J& j : joints) {
    const std::string where = "joint " + squote(j.name) + " (line " + std::to_string(j.line) + ")";
    if (!link_line.count(j.parent))
      fail(where + " names the parent link " + squote(j.parent) + ", which is not a <link> of the robot");
    if (!link_line.count(j.child))
      fail(where + " names the child link " + squote(j.child) + ", which is not a <link> of the robot");
    if (j.parent == j.child) fail(where + " connects link " + squote(j.child) + " to itself");
    const auto [it, fresh] = parent_joint.emplace(j.child, j.name);
    if (!fresh)
      fail("link " + squote(j.child) + " is the child of two joints, " + squote(it->second) + " and " + squote(j.name) +
           "; a URDF is a tree (one parent joint per link)");
    children[j.parent].push_back(j.child);
  }
  std::vector<std::string> roots;
  for (const auto& kv : link_line)
    if (!parent_joint.count(kv.first)) roots.push_back(kv.first);
  if (link_line.empty()) return;  // urdfdom: no link
  if (roots.empty()) fail("the joints form a cycle through every link: there is no root link (a URDF is a tree)");
  if (roots.size() > 1)
    fail("the links are not one tree: " + std::to_string(roots.size()) + " links have no parent joint (" +
         name_list(roots) + "); connect them with joints to one root link");
  std::map<std::string, bool> reached{{roots.front(), true}};
  std::vector<std::string> queue{roots.front()};
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const auto it = children.find(queue[k]);
    if (it == children.end()) continue;
    for (const std::string& c : it->second)
      if (reached.emplace(c, true).second) queue.push_back(c);
  }
  if (queue.size() != link_line.size()) {
    std::vector<std::string> lost;
    for (const auto& kv : link_line)
      if (!reached.count(kv.first)) lost.push_back(kv.first);
    fail("link" + std::string(lost.size() == 1 ? " " : "s ") + name_list(lost) +
         " cannot be reached from the root link " + squote(roots.front()) +
         ": their joints form a cycle (a URDF is one tree; their mass would be ignored)");
  }
}

}  // namespace

namespace {

constexpr std::size_t kMaxUrdfBytes = 16u << 20;

/// A stream's whole text (standard input, a pipe, a FIFO, /dev/stdin, a
/// process substitution), at most 16 MiB: xacro robot.urdf.xacro | wmr_sim
/// --robot - (issue 24). Read once per process and kept, since a stream cannot
/// be read twice and a batch prepares the robot for every scenario.
std::string read_stream(const std::string& path) {
  static std::mutex mu;
  static std::map<std::string, std::string> kept;
  std::lock_guard<std::mutex> lock(mu);
  if (const auto it = kept.find(path); it != kept.end()) return it->second;
  int fd = 0;
  if (path != "-") {
    // Non-blocking open: a FIFO nobody writes to would block open() forever.
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) {
      const int e = errno;
      fail(std::string("cannot open it: ") + std::strerror(e));
    }
  }
  if (::isatty(fd)) {
    if (fd != 0) ::close(fd);
    fail("is a terminal: pipe the URDF in (xacro robot.urdf.xacro | wmr_sim --robot -)");
  }
  std::string text;
  char buf[65536];
  // A FIFO without a writer reads as the end at once: a writer is waited for 1 s
  // (one opening it just after us), then it is "empty". Once data comes, reads block.
  bool waiting = fd != 0;
  for (int polls = 0;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (waiting && (n == 0 || (n < 0 && errno == EAGAIN)) && text.empty() && polls < 100) {
      ++polls;
      struct timespec ten_ms = {0, 10000000};
      ::nanosleep(&ten_ms, nullptr);
      continue;
    }
    if (waiting && n > 0) {
      waiting = false;
      ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    }
    if (n == 0 || (n < 0 && errno == EAGAIN && text.empty())) break;
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      const int e = errno;
      if (fd != 0) ::close(fd);
      fail(std::string("read error: ") + std::strerror(e));
    }
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > kMaxUrdfBytes) {
      if (fd != 0) ::close(fd);
      fail("is larger than 16 MiB: not a robot description (a device that never ends?)");
    }
  }
  if (fd != 0) ::close(fd);
  if (text.empty() && fd != 0) fail("is empty (a pipe or FIFO nobody wrote to within 1 s, or an empty device)");
  kept.emplace(path, text);
  return text;
}

}  // namespace

std::string read_urdf_file(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) fail("no file name given");
  if (path == "-") return read_stream(path);  // standard input
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) fail("file not found");
  if (st.type() == fs::file_type::directory) fail("is a directory, not a URDF file");
  // A pipe or FIFO (/dev/stdin of a pipe, <(xacro ...)) and a character device: read as a stream, bounded.
  if (st.type() == fs::file_type::fifo || st.type() == fs::file_type::character) return read_stream(path);
  if (st.type() != fs::file_type::regular) fail("is not a regular file, a pipe or a device (a socket?)");
  constexpr std::uintmax_t kMaxBytes = kMaxUrdfBytes;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxBytes) fail("is larger than 16 MiB: not a robot description");
  errno = 0;
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in) {
    const int err = errno;
    fail(std::string("cannot open the file") + (err ? std::string(": ") + std::strerror(err) : std::string()));
  }
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail("read error");
  return text;
}

PreparsedText preparse(const std::string& input) {
  PreparsedText out;
  std::string& text = out.text;
  text = input;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // UTF-8 BOM
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) fail(input.empty() ? "the file is empty" : "the file is empty (only white space)");
  if (text[first] != '<') fail("not an XML file: it starts with \"" + excerpt(text, first, 20) + "\" instead of '<'");
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    fail("not a text file: it contains a NUL byte at offset " + std::to_string(nul));
  check_utf8(text);
  std::size_t comments = 0;
  out.without_comments = strip_comments(text, &comments);
  // Each comment is a node of TinyXML's tree too (2.3 million in 16 MiB took 300 MB; issue 26 I).
  if (comments > kMaxXmlElements)
    fail("more than " + std::to_string(kMaxXmlElements) +
         " XML comments: not a robot description (the limit protects the XML parsers)");
  check_no_xacro(out.without_comments);
  check_xml_bounds(out.without_comments);
  return out;
}

// ---------------------------------------------------------------- text checks

// Offset of the first byte that is not part of well-formed UTF-8 (Unicode
// Table 3-7: no overlong forms, no surrogates, nothing above U+10FFFF), or npos.
// TinyXML 2.6.2 (used by urdfdom too) trusts a lead byte: one that announces
// more continuation bytes than the text has makes it step past the end of the
// buffer (a heap over-read found by fuzzing). So no text reaches it unchecked.
void check_utf8(const std::string& s) {
  std::size_t len = 0;
  const std::size_t at = invalid_utf8_at(s, len);
  if (at == std::string::npos) return;
  static const char hex[] = "0123456789ABCDEF";
  const unsigned char c = static_cast<unsigned char>(s[at]);
  const std::string byte = std::string("0x") + hex[c >> 4] + hex[c & 15];
  const std::size_t line_start = s.rfind('\n', at == 0 ? 0 : at - 1);
  const std::size_t column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
  std::string why;
  if (len == 0)
    why = "byte " + byte + " cannot start a UTF-8 character";
  else if (at + len > s.size())
    why = "byte " + byte + " starts a " + std::to_string(len) + "-byte UTF-8 character that the file cuts short";
  else
    why = "byte " + byte + " starts a malformed " + std::to_string(len) + "-byte UTF-8 sequence";
  fail("not valid UTF-8 text: " + why + " (line " + std::to_string(line_of(s, at)) + ", column " +
       std::to_string(column) + ", byte offset " + std::to_string(at) +
       "); convert the file to UTF-8, e.g. `iconv -f latin1 -t utf-8`");
}

// XML comments replaced by spaces (newlines kept so line numbers stay right);
// an unterminated comment runs to the end of the text.
std::string strip_comments(const std::string& s, std::size_t* count) {
  std::string out = s;
  std::size_t pos = 0;
  if (count) *count = 0;
  while ((pos = out.find("<!--", pos)) != std::string::npos) {
    if (count) ++*count;
    std::size_t end = out.find("-->", pos + 4);
    end = (end == std::string::npos) ? out.size() : end + 3;
    for (std::size_t i = pos; i < end; ++i)
      if (out[i] != '\n') out[i] = ' ';
    pos = end;
  }
  return out;
}

// Leftover xacro: the first hit (outside comments) is reported. The
// namespace declaration xmlns:xacro="..." is no leftover: xacro keeps it on
// <robot> in the files it writes (TurtleBot3, Pioneer 3-DX, Husky, ...), and
// urdfdom parses them.
void check_no_xacro(const std::string& text) {
  const std::string& s = text;
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::string what;
    if (s[i] == '$' && i + 1 < n && (s[i + 1] == '{' || s[i + 1] == '(')) {
      const char close = s[i + 1] == '{' ? '}' : ')';
      const std::size_t end = s.find(close, i + 2);
      if (end != std::string::npos && end - i < 60 && s.find('\n', i) > end) {
        what = "`" + s.substr(i, end - i + 1) + "`";
      } else {
        what = "`" + excerpt(s, i, 20) + "`";
      }
      what += s[i + 1] == '{' ? " expression" : " substitution";
    } else if (s.compare(i, 6, "xacro:") == 0 && (i == 0 || !is_name_char(s[i - 1]))) {
      std::size_t e = i + 6;
      while (e < n && is_name_char(s[e])) ++e;
      const std::string name = s.substr(i, e - i);
      std::size_t b = i;
      while (b > 0 && is_space(s[b - 1])) --b;
      if (b > 0 && s[b - 1] == '/') {
        --b;
        while (b > 0 && is_space(s[b - 1])) --b;
      }
      std::size_t a = e;
      while (a < n && is_space(s[a])) ++a;
      if (b > 0 && s[b - 1] == '<') {
        what = "a <" + name + "> element";
      } else if (a < n && s[a] == '=' && i > 0 && is_space(s[i - 1])) {
        what = "an " + name + " attribute";
      }
    }
    if (!what.empty())
      fail(
          "still contains xacro (" + what + " on line " + std::to_string(line_of(s, i)) +
          "); run xacro first: `xacro robot.urdf.xacro | wmr_sim --robot -`, or `xacro robot.urdf.xacro > robot.urdf`");
  }
}

// ---------------------------------------------------------------- bounds

// One pass over the text, no recursion and no allocation per element: the
// sizes TinyXML and urdfdom are fed are bounded before they see the text
// (TinyXML's parse is quadratic in the depth and in the attributes of one
// element, urdfdom's model is destroyed recursively along a chain of links).
// Also refused here: a DTD (<!DOCTYPE>, entities), a second root element and
// text after the root. Anything else malformed is left to TinyXML's message.
void check_xml_bounds(const std::string& s) {
  const std::size_t n = s.size();
  std::size_t depth = 0, elements = 0, links = 0, joints = 0, others = 0;
  bool root_closed = false;
  auto where = [&](std::size_t at) { return " (line " + std::to_string(line_of(s, at)) + ")"; };
  auto why = std::string(": not a robot description (the limit protects the XML parsers)");
  std::size_t i = 0;
  while (i < n) {
    const char c = s[i];
    if (c != '<') {
      if (root_closed && !is_space(c))
        fail("text after the end of the root element: \"" + excerpt(s, i, 20) + "\"" + where(i) +
             "; a URDF has exactly one <robot> element");
      ++i;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0) {  // processing instruction, <?xml ...?>
      if (++others > kMaxXmlElements)  // a node of TinyXML's tree each (3 million took 380 MB)
        fail("more than " + std::to_string(kMaxXmlElements) + " XML processing instructions and CDATA sections" +
             where(i) + why);
      const std::size_t e = s.find("?>", i + 2);
      if (e == std::string::npos) return;  // TinyXML's error
      i = e + 2;
      continue;
    }
    if (s.compare(i, 9, "<![CDATA[") == 0) {
      if (++others > kMaxXmlElements)
        fail("more than " + std::to_string(kMaxXmlElements) + " XML processing instructions and CDATA sections" +
             where(i) + why);
      const std::size_t e = s.find("]]>", i + 9);
      if (e == std::string::npos) return;
      i = e + 3;
      continue;
    }
    if (s.compare(i, 2, "<!") == 0)
      fail("a <!" +
           excerpt(s.substr(i + 2, std::min<std::size_t>(s.find_first_of(" \t\r\n>[", i + 2) - i - 2, 20)), 0, 20) +
           " declaration" + where(i) +
           ": document type definitions and entities are not supported in a URDF; remove it");
    if (s.compare(i, 2, "</") == 0) {
      const std::size_t e = s.find('>', i + 2);
      if (e == std::string::npos) return;
      if (depth > 0 && --depth == 0) root_closed = true;
      i = e + 1;
      continue;
    }
    // A start tag: its name, then attributes up to '>' (quoted values may hold '>').
    const std::size_t at = i;
    std::size_t k = i + 1;
    while (k < n && is_name_char(s[k])) ++k;
    const std::size_t name_len = k - i - 1;
    const auto tag = [&] { return excerpt(s.substr(i + 1, std::min<std::size_t>(name_len, 40)), 0, 40); };
    if (root_closed)
      fail("a second root element <" + tag() + ">" + where(at) +
           " after the end of the first; a URDF has exactly one <robot> element");
    if (++elements > kMaxXmlElements) fail("more than " + std::to_string(kMaxXmlElements) + " XML elements" + why);
    if (depth == 1 && name_len == 4 && s.compare(i + 1, 4, "link") == 0 && ++links > kMaxLinks)
      fail("more than " + std::to_string(kMaxLinks) + " <link> elements" + where(at) + why);
    if (depth == 1 && name_len == 5 && s.compare(i + 1, 5, "joint") == 0 && ++joints > kMaxJoints)
      fail("more than " + std::to_string(kMaxJoints) + " <joint> elements" + where(at) + why);
    std::size_t attributes = 0;
    char quote = 0;
    bool closed = false, empty_element = false;
    for (; k < n; ++k) {
      const char d = s[k];
      if (quote) {
        if (d == quote) quote = 0;
      } else if (d == '"' || d == '\'') {
        quote = d;
      } else if (d == '=') {
        if (++attributes > kMaxAttributes)
          fail("an element <" + tag() + ">" + where(at) + " has more than " + std::to_string(kMaxAttributes) +
               " attributes" + why);
      } else if (d == '>') {
        closed = true;
        empty_element = k > i && s[k - 1] == '/';
        break;
      }
    }
    if (!closed) return;  // an unterminated tag: TinyXML's error
    if (!empty_element && ++depth > kMaxXmlDepth)
      fail("the XML elements are nested more than " + std::to_string(kMaxXmlDepth) + " levels deep" + where(at) + why);
    i = k + 1;
  }
}

// ---------------------------------------------------------------- TinyXML pass

void check_xml(const PreparsedText& in) {
  const std::string& text = in.text;
  const std::string& stripped = in.without_comments;
  TiXmlDocument doc;
  doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) {
    std::string msg = std::string("malformed XML: ") + (doc.ErrorDesc() ? doc.ErrorDesc() : "parse error");
    while (!msg.empty() && (msg.back() == '.' || msg.back() == ' ')) msg.pop_back();
    if (doc.ErrorRow() > 0 && doc.ErrorCol() > 0)
      msg += " at line " + std::to_string(doc.ErrorRow()) + ", column " + std::to_string(doc.ErrorCol());
    if (stripped.find("</robot") == std::string::npos) msg += "; the file looks truncated (no closing </robot> tag)";
    fail(msg);
  }
  const TiXmlElement* root = doc.RootElement();
  if (root == nullptr) fail("not a URDF file: no XML element found");
  if (root->ValueStr() != "robot") {
    std::string msg = "not a URDF file: the root element is <" + root->ValueStr() + ">, expected <robot>";
    if (root->ValueStr() == "sdf") msg += " (this is an SDF file)";
    fail(msg);
  }
  check_tree(root);
  check_finite_attributes(root);
}

}  // namespace wmr::urdf::detail
