// CSV fields per RFC 4180.
#pragma once

#include <string>
#include <string_view>

namespace suspopt {

// `text` as one CSV field: as it is when it holds no comma, quote, CR or LF and does not start or
// end with a space; otherwise between double quotes with each quote doubled.
std::string CsvField(std::string_view text);

}  // namespace suspopt
