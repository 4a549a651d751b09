#include "python/arguments.h"

#include <pybind11/pybind11.h>

#include <algorithm>

#include "core/common/error.h"
#include "core/common/names.h"

namespace suspopt::python {

void CheckItems(const std::vector<std::string>& items, const std::string& keyword, bool required) {
  if (required && items.empty()) {
    throw InputError(keyword + " is empty: name at least one");
  }
  for (auto it = items.begin(); it != items.end(); ++it) {
    if (std::find(items.begin(), it, *it) != it) {
      throw InputError(keyword + ": " + Quoted(*it) + " given twice");
    }
  }
}

const std::string& CheckedPath(const std::string& path) {
  if (path.find('\0') != std::string::npos) throw pybind11::value_error("embedded null byte");
  return path;
}

std::vector<std::string> CheckedPaths(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) CheckedPath(path);
  return paths;
}

}  // namespace suspopt::python
