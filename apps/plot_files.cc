#include "apps/plot_files.h"

#include "core/common/names.h"
#include "core/io/internal/gnuplot.h"
#include "core/io/output_file.h"

namespace suspopt::cli {

std::vector<std::string> PlotPaths(const std::string& path_stem) {
  return {path_stem + ".svg", path_stem + ".png", path_stem + ".gp"};
}

void WritePlotFiles(std::string_view what, std::string_view svg_terminal,
                    std::string_view png_terminal, const std::string& body,
                    const std::string& path_stem) {
  const std::string svg_script = "set terminal " + std::string(svg_terminal) + "\n" + body;
  const std::string svg = RenderGnuplot(svg_script);
  const std::string png = RenderGnuplot("set terminal " + std::string(png_terminal) + "\n" + body);
  const std::vector<std::string> paths = PlotPaths(path_stem);
  WriteOutputFile(paths[0], svg);
  WriteOutputFile(paths[1], png);
  WriteOutputFile(paths[2], "# " + OneLine(what) + ". Redraw: gnuplot " + OneLine(paths[2]) +
                                " > " + OneLine(paths[0]) + "\n" + svg_script);
}

}  // namespace suspopt::cli
