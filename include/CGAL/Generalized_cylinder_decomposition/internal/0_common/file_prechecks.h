// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_FILE_PRECHECKS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_FILE_PRECHECKS_H

// What a file must be for CGAL 5.5's readers to read it safely, checked before they run.
// The element counts that a header declares, against the bytes of the file: the readers
// reserve what the header declares, so a few bytes that claim a billion vertices would
// exhaust memory before the reader finds that they are not there. The faces of an ASCII
// OFF file: the reader casts every number of a face to an unsigned integer unchecked, so
// a negative or fractional count or index is undefined behaviour. And the PLY headers the
// reader does not survive.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// the next token of an OFF header, past comments
inline bool next_off_token(std::istream& in, std::string& token)
{
  while (in >> token) {
    if (token[0] != '#') return true;
    std::string rest_of_line;
    std::getline(in, rest_of_line);
  }
  return false;
}

// the least bytes of `vertices` and `faces` elements, against `size`
inline bool counts_fit(double vertices, double faces, double vertex_bytes, double face_bytes, std::size_t size,
                       std::string& error)
{
  if (vertices * vertex_bytes + faces * face_bytes <= double(size)) return true;
  std::ostringstream message;
  message << "the header declares " << std::uint64_t(vertices) << " vertices and " << std::uint64_t(faces)
          << " faces, more than the file's " << size << " bytes can hold";
  error = message.str();
  return false;
}

// the next line that is not empty and not a comment, less any comment, as CGAL's scanner
// takes it
inline bool next_off_line(std::istream& in, std::string& line)
{
  while (std::getline(in, line)) {
    const std::size_t comment = line.find('#');
    if (comment != std::string::npos) line.resize(comment);
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  }
  return false;
}

// the next word of `text`, which then starts after it; empty when there is none. Words
// are separated by white space, as `>>` into a string separates them: a stream per face
// was most of the time this check took.
inline std::string_view next_word(std::string_view& text)
{
  const auto is_space = [](char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
  std::size_t begin = 0;
  while (begin < text.size() && is_space(text[begin])) ++begin;
  std::size_t end = begin;
  while (end < text.size() && !is_space(text[end])) ++end;
  const std::string_view word = text.substr(begin, end - begin);
  text.remove_prefix(end);
  return word;
}

// true when `token` is an integer in [0, bound), which is then `value`: a number, as `>>`
// into a double reads one (a sign may lead), with nothing after it
inline bool integer_below(std::string_view token, double bound, double& value)
{
  // from_chars takes a minus but not a plus
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    if (!token.empty() && (token.front() == '+' || token.front() == '-')) return false;
  }
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size() && value >= 0. && value < bound &&
         value == std::floor(value);
}

// every face, after the vertices: a vertex count of at least 1 and at most the number of
// vertices, then that many vertex indices below it (colours may follow)
inline bool off_faces_are_integers(std::istream& in, std::size_t vertices, std::size_t faces, std::string& error)
{
  std::string line, rest_of_counts;
  std::getline(in, rest_of_counts);
  for (std::size_t v = 0; v < vertices; ++v)
    if (!next_off_line(in, line)) return true;  // too short: the reader finds it
  for (std::size_t f = 0; f < faces; ++f) {
    if (!next_off_line(in, line)) return true;
    std::string_view words(line);
    double count = 0., index = 0.;
    bool valid = integer_below(next_word(words), double(vertices) + 1., count) && count >= 1.;
    for (std::size_t k = 0; valid && k < std::size_t(count); ++k)
      valid = integer_below(next_word(words), double(vertices), index);
    if (!valid) {
      error = "face " + std::to_string(f) + " of the OFF file has a vertex count or index that is not an integer "
              "in range";
      return false;
    }
  }
  return true;
}

inline bool off_counts_fit(std::istream& in, std::size_t size, std::string& error)
{
  std::string token;
  if (!next_off_token(in, token) || token.size() < 3 || token.compare(token.size() - 3, 3, "OFF") != 0) return true;
  double counts[2];
  for (double& count : counts) {
    if (!next_off_token(in, token)) return true;
    std::istringstream number(token);
    if (!(number >> count) || !(count >= 0.)) return true;  // BINARY, or not a count: the reader decides
  }
  // an ASCII vertex is at least "0 0 0 ", a face at least "3 0 1 2" less its separators
  if (!counts_fit(counts[0], counts[1], 6., 6., size, error)) return false;
  return off_faces_are_integers(in, std::size_t(counts[0]), std::size_t(counts[1]), error);
}

// CGAL 5.5's PLY reader does not survive two headers, which are refused here: a property
// before any element (it takes it as one of the last element, of which there is none),
// and a vertex coordinate that is not a float or a double (it reads one as the other)
inline bool ply_property_is_readable(const std::string& element, std::istringstream& words, std::string& error)
{
  if (element.empty()) {
    error = "the PLY header has a property before any element";
    return false;
  }
  std::string type, name;
  words >> type >> name;
  if (element != "vertex" && element != "vertices") return true;
  if (type == "list") words >> name >> name;
  if (name != "x" && name != "y" && name != "z") return true;
  if (type == "float" || type == "float32" || type == "double" || type == "float64") return true;
  error = "the PLY vertex coordinate " + name + " is of type " + type + ": CGAL reads float or double coordinates";
  return false;
}

inline bool ply_counts_fit(std::istream& in, std::size_t size, std::string& error)
{
  std::string line, element;
  bool ascii = true;
  double vertices = 0., others = 0.;
  // the header's lines as CGAL's reader takes them: up to one whose first word is end_header
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword, name;
    double count = 0.;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword == "format") {
      words >> name;
      ascii = name == "ascii";
    } else if (keyword == "element") {
      element = "?";  // an element, though its name may be missing
      if (words >> element >> count && count >= 0.) (element == "vertex" ? vertices : others) += count;
    } else if (keyword == "property" && !ply_property_is_readable(element, words, error)) {
      return false;
    }
  }
  // a vertex has three coordinates of at least a byte each (two in ASCII), other elements one
  return counts_fit(vertices, others, ascii ? 6. : 3., ascii ? 2. : 1., size, error);
}

inline bool stl_counts_fit(std::istream& in, std::size_t size, std::string& error)
{
  char header[84] = {};
  if (!in.read(header, 84) || std::string(header, 5) == "solid") return true;  // ASCII: no count
  const auto byte = [&](int k) { return std::uint32_t(static_cast<unsigned char>(header[80 + k])); };
  const double triangles = double(byte(0) | (byte(1) << 8) | (byte(2) << 16) | (byte(3) << 24));
  return counts_fit(0., triangles, 0., 50., size > 84 ? size - 84 : 0, error);
}

// false, with the reason in `error`, when `in` (in `format`, "off", "ply" or "stl") is not
// safe for CGAL's reader, as above; `in` is then back at its start
inline bool file_is_readable(std::istream& in, std::size_t size, const std::string& format, std::string& error)
{
  const std::istream::pos_type start = in.tellg();
  bool fits = true;
  if (format == "off") fits = off_counts_fit(in, size, error);
  else if (format == "ply") fits = ply_counts_fit(in, size, error);
  else if (format == "stl") fits = stl_counts_fit(in, size, error);
  in.clear();
  in.seekg(start);
  return fits;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_FILE_PRECHECKS_H
