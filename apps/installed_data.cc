#include "apps/installed_data.h"

#include <filesystem>
#include <system_error>

namespace suspopt::cli {
namespace {

// PREFIX/share/suspopt/FOLDER when this executable is PREFIX/bin/suspopt and that folder exists.
std::string Installed(const char* folder) {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path dir = exe.parent_path().parent_path() / "share" / "suspopt" / folder;
  return std::filesystem::is_directory(dir, error) ? dir.string() : std::string();
}

}  // namespace

std::string DefaultDataDir() {
  const std::string installed = Installed("data");
  return installed.empty() ? SUSPOPT_SOURCE_DATA_DIR : installed;
}

std::string DefaultExamplesDir() {
  const std::string installed = Installed("examples");
  return installed.empty() ? SUSPOPT_SOURCE_EXAMPLES_DIR : installed;
}

std::string DefaultReportTemplate() {
  std::error_code error;
  const std::string installed = Installed("web");
  const std::filesystem::path page =
      std::filesystem::path(installed.empty() ? SUSPOPT_BUILD_WEB_DIR : installed) / "report.html";
  return std::filesystem::is_regular_file(page, error) ? page.string() : std::string();
}

}  // namespace suspopt::cli
