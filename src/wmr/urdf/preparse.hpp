// wmr-asmc -- the URDF loader's checks before urdfdom builds the model
// (docs/URDF.md, "How the file is read"). Each throws a detail::Failure
// (messages.hpp) for the first problem found. Not installed.
#pragma once

#include <cstddef>
#include <string>

namespace wmr::urdf::detail {

/// The bytes of a regular file of at most 16 MiB (no FIFO, device or directory).
std::string read_urdf_file(const std::string& path);

/// Text the XML parsers may see: not empty, starting with '<', no NUL byte,
/// well-formed UTF-8 (TinyXML 2.6.2 reads past the end of a multi-byte
/// character cut short), no leftover xacro.
struct PreparsedText {
  std::string text;              ///< the input without a UTF-8 byte order mark
  std::string without_comments;  ///< text with XML comments blanked (newlines kept)
};
PreparsedText preparse(const std::string& input);

/// The parts of preparse(), for tests.
void check_utf8(const std::string& text);
/// `count`, when given, receives the number of comments.
std::string strip_comments(const std::string& text, std::size_t* count = nullptr);
/// `${...}` / `$(...)` substitutions, `<xacro:...>` elements and `xacro:...`
/// attributes, with their line; the xmlns:xacro declaration is accepted.
void check_no_xacro(const std::string& without_comments);

/// The bounds of what the XML parsers are given (check_xml_bounds), each
/// named in its error message.
inline constexpr std::size_t kMaxXmlDepth = 64;         ///< nesting depth of elements
inline constexpr std::size_t kMaxXmlElements = 200000;  ///< elements in the file
inline constexpr std::size_t kMaxAttributes = 100;      ///< attributes of one element
inline constexpr std::size_t kMaxLinks = 1000;          ///< <link> children of <robot>
inline constexpr std::size_t kMaxJoints = 1000;         ///< <joint> children of <robot>
/// One linear, non-recursive scan (preparse() calls it): the limits above, no
/// DTD (<!DOCTYPE>, <!ENTITY>), one root element and nothing but white space
/// after it.
void check_xml_bounds(const std::string& without_comments);

/// TinyXML pass: well-formed XML, root element <robot>, every number of the
/// elements urdfdom reads finite (urdfdom would log a NaN and drop the element);
/// the links and joints one tree (every joint's parent and child a <link>, one
/// parent joint per link, one root, every link reachable from it).
void check_xml(const PreparsedText& text);

}  // namespace wmr::urdf::detail
