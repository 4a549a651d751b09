// The files of a plot drawn with gnuplot: the SVG, the PNG, and the SVG's script with its data
// inline (which draws it again).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace suspopt::cli {

// The files WritePlotFiles writes for `path_stem`: STEM.svg, STEM.png and STEM.gp.
std::vector<std::string> PlotPaths(const std::string& path_stem);

// Renders `body` (a gnuplot script that sets no terminal and no output) after `set terminal
// SVG_TERMINAL` and after `set terminal PNG_TERMINAL`, and writes STEM.svg, STEM.png and STEM.gp:
// the SVG's script after the comment line "# WHAT. Redraw: gnuplot STEM.gp > STEM.svg". Throws
// InputError when gnuplot is missing or fails, OutputError when a file cannot be written (each
// is written atomically, core/io/output_file.h).
void WritePlotFiles(std::string_view what, std::string_view svg_terminal,
                    std::string_view png_terminal, const std::string& body,
                    const std::string& path_stem);

}  // namespace suspopt::cli
