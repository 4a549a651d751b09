#include "core/common/names.h"

#include <cstdio>

#include "core/common/input_limits.h"
#include "core/common/internal/utf8.h"

namespace suspopt {
namespace {

// Code points that move the cursor, end a line or reorder text on a terminal.
bool IsControl(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0x2028 || c == 0x2029 ||
         (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) || c == 0xFEFF;
}

}  // namespace

std::string PartNameProblem(std::string_view name) {
  if (name.empty()) return "the name is empty";
  if (name.size() > limits::kMaxNameBytes) {
    return "the name is " + std::to_string(name.size()) + " bytes long, more than the limit of " +
           std::to_string(limits::kMaxNameBytes);
  }
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) {
      return "the name " + Quoted(name) + " contains " + Quoted(std::string_view(&c, 1)) +
             ": names of links, joints and points may hold only letters, digits, '_' and '-'" +
             (c == '.' ? " ('.' separates link and joint in ids such as lower_arm.front)" : "");
    }
  }
  return {};
}

std::string MechanismNameProblem(std::string_view name) {
  return TextProblem(name, "mechanism name", limits::kMaxMechanismNameBytes);
}

std::string TextProblem(std::string_view text, std::string_view what, std::size_t max_bytes) {
  std::string the = "the ";
  the.append(what);
  if (text.empty()) return the + " is empty";
  if (text.size() > max_bytes) {
    return the + " is " + std::to_string(text.size()) + " bytes long, more than the limit of " +
           std::to_string(max_bytes);
  }
  for (std::size_t i = 0; i < text.size();) {
    const auto c = DecodeUtf8(text, &i);
    if (!c) return the + " " + Quoted(text) + " is not valid UTF-8";
    if (IsControl(*c)) {
      return the + " " + Quoted(text) +
             " contains a control character (line breaks, tabs, escapes and direction overrides "
             "are not allowed)";
    }
  }
  return {};
}

std::string Printable(std::string_view text, std::size_t max_bytes) {
  std::string out;
  char escape[8];
  for (std::size_t i = 0; i < text.size();) {
    if (i >= max_bytes) {
      out += "...";
      break;
    }
    const std::size_t start = i;
    const auto c = DecodeUtf8(text, &i);
    if (!c) {
      std::snprintf(escape, sizeof escape, "\\x%02X", static_cast<unsigned char>(text[start]));
      out += escape;
      i = start + 1;
    } else if (*c == '\n') {
      out += "\\n";
    } else if (*c == '\t') {
      out += "\\t";
    } else if (*c == '\r') {
      out += "\\r";
    } else if (IsControl(*c)) {
      for (std::size_t k = start; k < i; ++k) {
        std::snprintf(escape, sizeof escape, "\\x%02X", static_cast<unsigned char>(text[k]));
        out += escape;
      }
    } else {
      out.append(text.substr(start, i - start));
    }
  }
  return out;
}

std::string Quoted(std::string_view text) {
  std::string out = "'";
  out += Printable(text, 60);
  out += '\'';
  return out;
}

std::string OneLine(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t start = i;
    const auto c = DecodeUtf8(text, &i);
    if (!c) {
      out += '?';
      i = start + 1;
    } else if (IsControl(*c)) {
      out += '?';
    } else {
      out.append(text.substr(start, i - start));
    }
  }
  return out;
}

}  // namespace suspopt
