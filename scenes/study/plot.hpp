// PNG plots of the study's CSV tables with gnuplot (pngcairo terminal).
#pragma once
#include <string>

#include "scenes/study/sweeps.hpp"

namespace tinydem::study {

// True when `gnuplot` runs and has the pngcairo terminal.
bool gnuplot_available();

// Writes DIR/<name>.gp (the terminal set-up, then body) and runs it in DIR,
// which makes DIR/<name>.png (written under another name, then renamed).
// A failing gnuplot is reported in the summary; the CSVs stay.
void plot(Output& out, const std::string& name, const std::string& body);

// gnuplot commands for a dashed vertical line at x with a label: the project's default.
std::string default_marker(double x, const std::string& text, double label_y = 0.97);

// A gnuplot string literal (single quotes) of text.
std::string gp_quote(const std::string& text);

}  // namespace tinydem::study
