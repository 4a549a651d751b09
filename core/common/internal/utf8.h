// Strict UTF-8 validation (RFC 3629): no overlong forms, no encoded surrogates, nothing above
// U+10FFFF, no truncated sequences.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace suspopt {

// Byte offset of the first byte that does not start a valid UTF-8 sequence; nullopt when all of
// `text` is valid.
std::optional<std::size_t> FirstInvalidUtf8(std::string_view text);

// Decodes the valid sequence at `text[*offset]` and advances `*offset` past it; returns the code
// point, or nullopt (offset unchanged) when no valid sequence starts there.
std::optional<char32_t> DecodeUtf8(std::string_view text, std::size_t* offset);

}  // namespace suspopt
