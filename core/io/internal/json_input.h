// Reading untrusted JSON text (a study's results, a command's result record) into nlohmann::json,
// with the one-line errors of docs/robustness.md.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/common/error.h"

namespace suspopt {

// Throws InputError "PATH: byte N: a NUL byte: not the JSON text of a WHAT" when `text` holds a
// NUL byte (nlohmann would stop reading there and accept the prefix).
void RefuseNulBytes(std::string_view text, const std::string& path, std::string_view what);

// The InputError "PATH: not JSON: <the parser's message>" for a parse error (or a number too
// large for a double), the parser's text made printable and at most 160 bytes.
InputError NotJsonError(const nlohmann::json::exception& e, const std::string& path);

// `text` parsed; throws as the two above.
nlohmann::json ParseJsonInput(std::string_view text, const std::string& path,
                              std::string_view what);

}  // namespace suspopt
