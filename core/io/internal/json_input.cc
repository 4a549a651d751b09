#include "core/io/internal/json_input.h"

#include "core/common/names.h"

namespace suspopt {

void RefuseNulBytes(std::string_view text, const std::string& path, std::string_view what) {
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw InputError(path + ": byte " + std::to_string(nul + 1) +
                     ": a NUL byte: not the JSON text of a " + std::string(what));
  }
}

InputError NotJsonError(const nlohmann::json::exception& e, const std::string& path) {
  // e.what() is "[json.exception.parse_error.N] parse error at line L, column C: ...", with the
  // bytes last read, which may be anything (or out_of_range.406 for a number too large for a
  // double).
  std::string what = e.what();
  if (const std::size_t at = what.find("] "); at != std::string::npos) what.erase(0, at + 2);
  return InputError(path + ": not JSON: " + Printable(what, 160));
}

nlohmann::json ParseJsonInput(std::string_view text, const std::string& path,
                              std::string_view what) {
  RefuseNulBytes(text, path, what);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw NotJsonError(e, path);
  }
}

}  // namespace suspopt
