// URDF -> RobotParameters. The rules are documented at the top of urdf.hpp.
#include "wmr/io/urdf.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <locale>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <utility>

namespace wmr {
namespace io {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kLateralDot = 0.99;   // |axis . y| above this: lateral axis
constexpr double kSymmetryTol = 1e-6;  // m: wheel placement / COM offsets
constexpr double kAgreeTol = 1e-9;     // relative: wheel mass, radius, inertia

// A problem with the input; becomes UrdfLoadResult::error.
struct Failure {
  std::string what;
};

[[noreturn]] void fail(std::string what) { throw Failure{std::move(what)}; }

// ---------------------------------------------------------------- formatting

std::string num(double v) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(6);
  os << v;
  return os.str();
}

std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string squote(const std::string& s) { return "'" + s + "'"; }

// "\xNN" for byte c, in messages.
void append_hex(std::string& out, unsigned char c) {
  static const char hex[] = "0123456789abcdef";
  out += "\\x";
  out += hex[c >> 4];
  out += hex[c & 15];
}

// Printable excerpt of at most n bytes, for messages: control bytes and bytes
// >= 0x80 (the text may not be UTF-8 yet, or be cut inside a character) as \xNN.
std::string excerpt(const std::string& s, std::size_t pos, std::size_t n) {
  std::string out;
  for (std::size_t i = pos; i < s.size() && out.size() < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == '\n' || c == '\r' || c == '\t') {
      out += ' ';
    } else if (c < 0x20 || c >= 0x7f) {
      append_hex(out, c);
    } else {
      out += static_cast<char>(c);
    }
  }
  if (pos + n < s.size()) out += "...";
  return out;
}

// One line: newlines and tabs become spaces, runs of spaces collapse, other
// control characters (ESC in a file name) are written as \xNN.
std::string one_line(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    const char c = (ch == '\n' || ch == '\r' || ch == '\t') ? ' ' : ch;
    if (c == ' ' && !out.empty() && out.back() == ' ') continue;
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      append_hex(out, u);
      continue;
    }
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

int line_of(const std::string& s, std::size_t pos) {
  return 1 + static_cast<int>(
                 std::count(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(std::min(pos, s.size())), '\n'));
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool is_name_char(char c) {
  const unsigned char u = static_cast<unsigned char>(c);
  return std::isalnum(u) != 0 || c == '_' || c == '-' || c == '.' || c == ':' || u >= 0x80;
}

// ---------------------------------------------------------------- text checks

// Offset of the first byte that is not part of well-formed UTF-8 (Unicode
// Table 3-7: no overlong forms, no surrogates, nothing above U+10FFFF), or npos.
// TinyXML 2.6.2 (used by urdfdom too) trusts a lead byte: one that announces
// more continuation bytes than the text has makes it step past the end of the
// buffer (a heap over-read found by fuzzing). So no text reaches it unchecked.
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
std::string strip_comments(const std::string& s) {
  std::string out = s;
  std::size_t pos = 0;
  while ((pos = out.find("<!--", pos)) != std::string::npos) {
    std::size_t end = out.find("-->", pos + 4);
    end = (end == std::string::npos) ? out.size() : end + 3;
    for (std::size_t i = pos; i < end; ++i)
      if (out[i] != '\n') out[i] = ' ';
    pos = end;
  }
  return out;
}

// Leftover xacro: the first hit (outside comments) is reported.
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
    } else if (s.compare(i, 11, "xmlns:xacro") == 0 && (i == 0 || !is_name_char(s[i - 1]))) {
      what = "an xmlns:xacro namespace declaration";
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
      fail("still contains xacro (" + what + " on line " + std::to_string(line_of(s, i)) +
           "); run xacro first, e.g. `xacro robot.urdf.xacro > robot.urdf`");
  }
}

// ---------------------------------------------------------------- TinyXML pass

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

void check_finite_attributes(const TiXmlElement* e) {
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
  for (; e != nullptr; e = e->NextSiblingElement()) {
    const auto it = numeric.find(e->ValueStr());
    if (it != numeric.end()) {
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
    check_finite_attributes(e->FirstChildElement());
  }
}

void check_xml(const std::string& text, const std::string& stripped) {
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
  check_finite_attributes(root);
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

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& text, std::vector<std::string>& errors) {
  static std::mutex mutex;
  static CaptureHandler* const capture = new CaptureHandler;
  std::lock_guard<std::mutex> lock(mutex);
  capture->errors.clear();
  console_bridge::OutputHandler* const previous = console_bridge::getOutputHandler();
  const console_bridge::LogLevel previous_level = console_bridge::getLogLevel();
  console_bridge::useOutputHandler(capture);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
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

// ---------------------------------------------------------------- geometry

struct Frame {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
};

Mat3 rotation(const urdf::Rotation& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z).toRotationMatrix(); }
Vec3 vector(const urdf::Vector3& v) { return Vec3(v.x, v.y, v.z); }
Frame frame(const urdf::Pose& pose) { return Frame{rotation(pose.rotation), vector(pose.position)}; }
Frame compose(const Frame& a, const Frame& b) { return Frame{a.R * b.R, a.R * b.p + a.p}; }

Mat3 inertia_tensor(const urdf::Inertial& in) {
  Mat3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return I;
}

bool finite(const urdf::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const urdf::Pose& p) {
  const urdf::Rotation& q = p.rotation;
  return finite(p.position) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

bool agree(double x, double y) { return std::abs(x - y) <= kAgreeTol * std::max(std::abs(x), std::abs(y)); }

std::vector<urdf::CollisionSharedPtr> collisions(const urdf::Link& link) {
  std::vector<urdf::CollisionSharedPtr> out = link.collision_array;
  if (out.empty() && link.collision) out.push_back(link.collision);
  return out;
}

const urdf::Cylinder* as_cylinder(const urdf::CollisionSharedPtr& c) {
  if (!c || !c->geometry || c->geometry->type != urdf::Geometry::CYLINDER) return nullptr;
  return dynamic_cast<const urdf::Cylinder*>(c->geometry.get());
}

// NaN/Inf in any number the loader uses (urdfdom may let some through).
void check_finite_model(const urdf::ModelInterface& model) {
  for (const auto& kv : model.links_) {
    const urdf::Link& link = *kv.second;
    const std::string who = "link " + squote(link.name);
    if (link.inertial) {
      const urdf::Inertial& in = *link.inertial;
      const double v[] = {in.mass, in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
      for (double x : v)
        if (!std::isfinite(x)) fail("non-finite number (NaN/Inf) in the <inertial> of " + who);
      if (!finite(in.origin)) fail("non-finite number (NaN/Inf) in the <inertial><origin> of " + who);
    }
    for (const auto& c : collisions(link)) {
      if (!c) continue;
      if (!finite(c->origin)) fail("non-finite number (NaN/Inf) in a <collision><origin> of " + who);
      if (const urdf::Cylinder* cyl = as_cylinder(c))
        if (!std::isfinite(cyl->radius) || !std::isfinite(cyl->length))
          fail("non-finite number (NaN/Inf) in a <cylinder> collision of " + who);
    }
  }
  for (const auto& kv : model.joints_) {
    const urdf::Joint& j = *kv.second;
    if (!finite(j.parent_to_joint_origin_transform))
      fail("non-finite number (NaN/Inf) in the <origin> of joint " + squote(j.name));
    if (!finite(j.axis)) fail("non-finite number (NaN/Inf) in the <axis> of joint " + squote(j.name));
  }
}

// Warns about an inertia tensor no rigid body can have.
void check_inertia_physical(const urdf::Link& link, std::vector<std::string>& warnings) {
  if (!link.inertial) return;
  const Mat3 I = inertia_tensor(*link.inertial);
  const Eigen::SelfAdjointEigenSolver<Mat3> es(I, Eigen::EigenvaluesOnly);
  const Vec3 l = es.eigenvalues();  // ascending
  const double tol = 1e-9 * std::max(std::abs(l.sum()), 1e-300);
  if (l(0) < -tol || l(0) + l(1) < l(2) - tol)
    warnings.push_back("the inertia tensor of link " + squote(link.name) + " (principal moments " + vec(l) +
                       " kg m^2) is not physically possible: it must be positive semi-definite and satisfy "
                       "the triangle inequality");
}

// ---------------------------------------------------------------- the robot

struct LinkNode {
  urdf::LinkConstSharedPtr link;
  Frame T;                    // link frame in the base (root) frame
  std::string movable_above;  // first non-fixed joint between root and link ("" if none)
  int wheel = -1;             // index of the drive wheel whose subtree holds the link
};

struct Wheel {
  urdf::JointConstSharedPtr joint;
  std::size_t node = 0;  // index of the child link in the node list
  Vec3 origin_base;      // joint origin in the base frame
  Vec3 axis_wheel;       // unit joint axis, wheel frame
  Vec3 axis_base;        // unit joint axis, base frame
  double mass = 0, I_W = 0, I_D = 0, r = 0;
};

std::string joint_list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + squote(names[i]);
  return s;
}

std::vector<std::size_t> subtree(const std::vector<LinkNode>& nodes, const std::map<std::string, std::size_t>& index,
                                 std::size_t start) {
  std::vector<std::size_t> out{start};
  for (std::size_t k = 0; k < out.size(); ++k)
    for (const auto& child : nodes[out[k]].link->child_links)
      if (child) out.push_back(index.at(child->name));
  return out;
}

UrdfRobot interpret(const urdf::ModelInterface& model) {
  UrdfRobot robot;
  std::vector<std::string>& warnings = robot.warnings;
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) fail("the URDF has no root link");

  // Link frames at the zero configuration, breadth first from the root.
  std::vector<LinkNode> nodes;
  std::map<std::string, std::size_t> index;
  nodes.push_back(LinkNode{root, Frame{}, "", -1});
  index[root->name] = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const LinkNode parent = nodes[k];
    for (const auto& child : parent.link->child_links) {
      if (!child || !child->parent_joint) continue;
      if (index.count(child->name)) fail("link " + squote(child->name) + " appears twice in the tree");
      const urdf::Joint& j = *child->parent_joint;
      LinkNode node{child, compose(parent.T, frame(j.parent_to_joint_origin_transform)), parent.movable_above, -1};
      if (node.movable_above.empty() && j.type != urdf::Joint::FIXED) node.movable_above = j.name;
      index[child->name] = nodes.size();
      nodes.push_back(node);
    }
  }

  for (const LinkNode& n : nodes) {
    if (n.link->inertial && n.link->inertial->mass < 0)
      fail("link " + squote(n.link->name) + " has negative mass " + num(n.link->inertial->mass) + " kg");
    check_inertia_physical(*n.link, warnings);
  }

  // Drive wheel candidates: continuous/revolute joints hanging from the root
  // through fixed joints only.
  std::vector<Wheel> wheels;
  std::vector<std::string> not_lateral, below_movable;
  const Vec3 y_base = Vec3::UnitY();
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    const urdf::JointConstSharedPtr j = nodes[k].link->parent_joint;
    if (j->type != urdf::Joint::CONTINUOUS && j->type != urdf::Joint::REVOLUTE) continue;
    const Vec3 axis = vector(j->axis);
    const double norm = axis.norm();
    const Vec3 axis_base = norm > 0 ? Vec3(nodes[k].T.R * axis / norm) : Vec3::Zero();
    const bool lateral = std::abs(axis_base.dot(y_base)) > kLateralDot;
    const LinkNode& parent = nodes[index.at(j->parent_link_name)];
    if (!parent.movable_above.empty()) {
      if (lateral)
        below_movable.push_back("joint " + squote(j->name) +
                                " has a lateral axis but is mounted below the movable joint " +
                                squote(parent.movable_above) + ", so it counts as part of the platform");
      continue;
    }
    if (!lateral) {
      bool has_cylinder = false;
      for (const auto& c : collisions(*nodes[k].link)) has_cylinder = has_cylinder || as_cylinder(c) != nullptr;
      if (has_cylinder)
        not_lateral.push_back("joint " + squote(j->name) + " carries a cylinder (a wheel?) but its axis (" +
                              (norm > 0 ? vec(axis_base) : std::string("zero")) +
                              " in the base frame) is not lateral (|axis . y| = " +
                              num(std::abs(axis_base.dot(y_base))) + ", needs > 0.99)");
      continue;
    }
    Wheel w;
    w.joint = j;
    w.node = k;
    w.origin_base = nodes[k].T.p;
    w.axis_wheel = axis / norm;
    w.axis_base = axis_base;
    wheels.push_back(w);
  }

  const std::string wheel_def = " (joints of type continuous/revolute with a lateral axis)";
  if (wheels.size() < 2) {
    std::string msg = wheels.empty() ? "no drive wheel found" : "only 1 drive wheel found";
    msg += wheel_def + "; a differential-drive robot needs exactly 2";
    for (const auto& s : not_lateral) msg += "; " + s;
    for (const auto& s : below_movable) msg += "; " + s;
    fail(msg);
  }
  if (wheels.size() > 2) {
    std::vector<std::string> names;
    for (const Wheel& w : wheels) names.push_back(w.joint->name);
    fail(std::to_string(wheels.size()) + " drive wheels found" + wheel_def + ": " + joint_list(names) +
         "; more than two drive wheels (e.g. a skid-steer robot) is not supported, the model needs exactly 2");
  }

  // Left = larger y (REP-103: y points left).
  if (wheels[0].origin_base.y() > wheels[1].origin_base.y()) std::swap(wheels[0], wheels[1]);
  Wheel& right = wheels[0];
  Wheel& left = wheels[1];
  robot.right_wheel_joint = right.joint->name;
  robot.left_wheel_joint = left.joint->name;

  for (int w = 0; w < 2; ++w)
    for (std::size_t k : subtree(nodes, index, wheels[w].node)) nodes[k].wheel = w;

  // Wheels: mass, inertia about the joint origin, radius.
  for (Wheel& w : wheels) {
    const LinkNode& wn = nodes[w.node];
    const std::string who = "wheel link " + squote(wn.link->name) + " (joint " + squote(w.joint->name) + ")";
    const std::vector<std::size_t> parts = subtree(nodes, index, w.node);
    Mat3 I = Mat3::Zero();
    Vec3 first_moment = Vec3::Zero();
    for (std::size_t k : parts) {
      const urdf::InertialSharedPtr& in = nodes[k].link->inertial;
      if (!in) continue;
      const Mat3 R_wl = wn.T.R.transpose() * nodes[k].T.R;  // link -> wheel frame
      const Mat3 R_wi = R_wl * rotation(in->origin.rotation);
      const Vec3 d = R_wl * vector(in->origin.position) + wn.T.R.transpose() * (nodes[k].T.p - wn.T.p);
      I += R_wi * inertia_tensor(*in) * R_wi.transpose() + in->mass * (d.dot(d) * Mat3::Identity() - d * d.transpose());
      first_moment += in->mass * d;
      w.mass += in->mass;
    }
    if (!(w.mass > 0))
      fail("the wheel mass m_W must be positive, but " + who + " has mass " + num(w.mass) + " kg" +
           (wn.link->inertial ? "" : " (no <inertial>)"));
    const Vec3 z_wheel = wn.T.R.transpose() * Vec3::UnitZ();
    w.I_W = w.axis_wheel.dot(I * w.axis_wheel);
    w.I_D = z_wheel.dot(I * z_wheel);
    const Vec3 com = first_moment / w.mass;
    if (com.norm() > kSymmetryTol)
      warnings.push_back("the centre of mass of " + who + " is " + num(com.norm()) +
                         " m from its joint origin; the model assumes it on the axle");
    // Rotational symmetry about the axle: equal diameters, no axle/plane products.
    {
      const Vec3 u = w.axis_wheel.unitOrthogonal();
      const Vec3 v = w.axis_wheel.cross(u);
      const double Iuu = u.dot(I * u), Ivv = v.dot(I * v), Iuv = u.dot(I * v);
      const double Iau = w.axis_wheel.dot(I * u), Iav = w.axis_wheel.dot(I * v);
      const double spread = std::sqrt((Iuu - Ivv) * (Iuu - Ivv) + 4 * Iuv * Iuv);
      // 1 % of the diameter inertia: CAD-exported wheels carry tiny asymmetries.
      const double scale = 0.01 * std::max(std::max(Iuu, Ivv), 1e-300);
      if (spread > scale || std::abs(Iau) > scale || std::abs(Iav) > scale)
        warnings.push_back("the inertia of " + who +
                           " is not rotationally symmetric about its axle; I_D is taken at joint angle 0");
    }
    if (w.axis_base.y() < 0)
      warnings.push_back("the axis of wheel joint " + squote(w.joint->name) +
                         " points to -y in the base frame: a positive velocity of that joint rolls the wheel "
                         "backwards (the model's wheel rates are positive forward)");

    // Radius: cylinder collisions of the wheel link, else of its descendants.
    std::vector<std::size_t> search{w.node};
    bool found = false;
    std::vector<std::string> other_geometry;
    for (int pass = 0; pass < 2 && !found; ++pass) {
      if (pass == 1) search.assign(parts.begin() + 1, parts.end());
      for (std::size_t k : search) {
        for (const auto& c : collisions(*nodes[k].link)) {
          const urdf::Cylinder* cyl = as_cylinder(c);
          if (cyl == nullptr) {
            if (c && c->geometry) {
              static const char* names[] = {"sphere", "box", "cylinder", "mesh"};
              const int t = static_cast<int>(c->geometry->type);
              other_geometry.push_back(t >= 0 && t < 4 ? names[t] : "unknown");
            }
            continue;
          }
          const Vec3 cyl_axis = (wn.T.R.transpose() * nodes[k].T.R) * rotation(c->origin.rotation) * Vec3::UnitZ();
          if (std::abs(cyl_axis.dot(w.axis_wheel)) < kLateralDot)
            warnings.push_back("the cylinder collision of link " + squote(nodes[k].link->name) +
                               " is not aligned with the axle of joint " + squote(w.joint->name) +
                               " (URDF cylinders lie along the collision frame's z axis); only its radius is used");
          if (!found || cyl->radius > w.r) w.r = cyl->radius;
          found = true;
        }
      }
    }
    if (!found) {
      std::string msg = who + " has no <cylinder> collision, which is where the wheel radius r comes from";
      if (!other_geometry.empty()) {
        msg += " (found only";
        for (const auto& g : other_geometry) msg += " " + g;
        msg += " collision geometry)";
      }
      fail(msg);
    }
    if (!(w.r > 0))
      fail("the wheel radius r must be positive, but the cylinder collision radius of " + who + " is " + num(w.r) +
           " m");
  }

  if (!agree(right.r, left.r))
    fail("the wheel radii differ: right " + num(right.r) + " m (joint " + squote(right.joint->name) + "), left " +
         num(left.r) + " m (joint " + squote(left.joint->name) + "); the model needs equal wheels");
  if (!agree(right.mass, left.mass))
    fail("the wheel masses differ: right " + num(right.mass) + " kg (joint " + squote(right.joint->name) + "), left " +
         num(left.mass) + " kg (joint " + squote(left.joint->name) + "); the model needs equal wheels");
  if (!agree(right.I_W, left.I_W) || !agree(right.I_D, left.I_D))
    warnings.push_back("the two wheels' inertias differ (I_W " + num(right.I_W) + " / " + num(left.I_W) + ", I_D " +
                       num(right.I_D) + " / " + num(left.I_D) + " kg m^2, right / left); their means are used");

  // Axle geometry.
  const Vec3 pR = right.origin_base, pL = left.origin_base;
  const double b = (pL.y() - pR.y()) / 2;
  if (!(b > 0))
    fail("the two drive wheels " + squote(right.joint->name) + " and " + squote(left.joint->name) +
         " have the same lateral position, so the half wheel separation b is 0");
  const Vec3 M = (pL + pR) / 2;
  if (std::abs(pL.x() - pR.x()) > kSymmetryTol || std::abs(pL.z() - pR.z()) > kSymmetryTol)
    warnings.push_back("the drive wheels are not coaxial (joint origins " + vec(pR) + " and " + vec(pL) +
                       " in the base frame differ in x or z); M is taken as their midpoint");
  if (std::abs(M.y()) > kSymmetryTol)
    warnings.push_back("the wheels are not at y = +-b in the base frame (axle midpoint M at y = " + num(M.y()) +
                       " m); a is measured from M");

  // Platform: every link outside the two wheel subtrees.
  double m_G = 0;
  Vec3 first_moment = Vec3::Zero();
  struct Body {
    double m;
    Vec3 c;
    double Izz;
  };
  std::vector<Body> bodies;
  for (const LinkNode& n : nodes) {
    if (n.wheel >= 0 || !n.link->inertial) continue;
    const urdf::Inertial& in = *n.link->inertial;
    const Mat3 R = n.T.R * rotation(in.origin.rotation);
    const Vec3 c = n.T.R * vector(in.origin.position) + n.T.p;
    const Mat3 I = R * inertia_tensor(in) * R.transpose();
    bodies.push_back(Body{in.mass, c, I(2, 2)});
    m_G += in.mass;
    first_moment += in.mass * c;
  }
  if (!(m_G > 0))
    fail("the platform mass m_G must be positive, but the links other than the drive wheels have a total mass of " +
         num(m_G) + " kg");
  const Vec3 G = first_moment / m_G;
  double I_G = 0;
  for (const Body& body : bodies) {
    const double dx = body.c.x() - G.x(), dy = body.c.y() - G.y();
    I_G += body.Izz + body.m * (dx * dx + dy * dy);
  }
  const Vec3 MG = G - M;
  if (std::abs(MG.y()) > kSymmetryTol)
    warnings.push_back("the platform centre of mass is " + num(MG.y()) +
                       " m to the side of the axle midpoint M (the model assumes it on the x axis through M)");

  RobotParameters<double>& p = robot.params;
  p.m_G = m_G;
  p.I_G = I_G;
  p.a = MG.x();
  p.m_W = (right.mass + left.mass) / 2;
  p.I_W = (right.I_W + left.I_W) / 2;
  p.I_D = (right.I_D + left.I_D) / 2;
  p.b = b;
  p.r = (right.r + left.r) / 2;

  if (p.I_G < 0)
    fail("the platform yaw inertia I_G = " + num(p.I_G) + " kg m^2 is negative; check the <inertia> values");
  if (p.I_W < 0 || p.I_D < 0)
    fail("the wheel inertia is negative (I_W = " + num(p.I_W) + ", I_D = " + num(p.I_D) +
         " kg m^2); check the wheels' <inertia> values");
  if (!p.valid()) fail("the resulting parameters are not valid (non-finite or out of range)");

  const double mr2 = p.m_W * p.r * p.r;
  if (p.I_W > mr2 * (1 + kAgreeTol))
    warnings.push_back("wheel inertia about its axle I_W = " + num(p.I_W) + " kg m^2 exceeds m_W r^2 = " + num(mr2) +
                       " kg m^2 (impossible for a real wheel, whose mass lies within radius r; Table 1 of the paper "
                       "has this value too, so it is accepted)");
  return robot;
}

UrdfRobot load(const std::string& input) {
  std::string text = input;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // UTF-8 BOM
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) fail(input.empty() ? "the file is empty" : "the file is empty (only white space)");
  if (text[first] != '<')
    fail("not an XML file: it starts with \"" + excerpt(text, first, 20) + "\" instead of '<'");
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    fail("not a text file: it contains a NUL byte at offset " + std::to_string(nul));
  check_utf8(text);
  const std::string stripped = strip_comments(text);
  check_no_xacro(stripped);
  check_xml(text, stripped);

  std::vector<std::string> errors;
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(text, errors);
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
  return interpret(*model);
}

void set_error(UrdfLoadResult& result, const std::string& source, const std::string& what) noexcept {
  try {
    result.ok = false;
    result.robot = UrdfRobot{};
    result.error = one_line(source + ": " + what);
  } catch (...) {
    result.error.clear();
  }
}

}  // namespace

UrdfLoadResult load_urdf_string(const std::string& xml, const std::string& source_name) noexcept {
  UrdfLoadResult result;
  try {
    result.robot = load(xml);
    result.ok = true;
  } catch (const Failure& f) {
    set_error(result, source_name, f.what);
  } catch (const std::exception& e) {
    set_error(result, source_name, std::string("internal error: ") + e.what());
  } catch (...) {
    set_error(result, source_name, "internal error");
  }
  return result;
}

UrdfLoadResult load_urdf_file(const std::string& path) noexcept {
  UrdfLoadResult result;
  const std::string name = path.empty() ? "<empty path>" : path;
  try {
    namespace fs = std::filesystem;
    if (path.empty()) fail("no file name given");
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (st.type() == fs::file_type::not_found) fail("file not found");
    if (st.type() == fs::file_type::directory) fail("is a directory, not a URDF file");
    // A FIFO would block forever and a device (/dev/zero) never ends: regular files only.
    if (st.type() != fs::file_type::regular) fail("is not a regular file (a device, FIFO or socket?)");
    constexpr std::uintmax_t kMaxBytes = 16u << 20;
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
    return load_urdf_string(text, name);
  } catch (const Failure& f) {
    set_error(result, name, f.what);
  } catch (const std::exception& e) {
    set_error(result, name, std::string("internal error: ") + e.what());
  } catch (...) {
    set_error(result, name, "internal error");
  }
  return result;
}

}  // namespace io
}  // namespace wmr
