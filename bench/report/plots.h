// gnuplot figures: a data CSV plus a .gp script beside it that writes NAME.png
// (pngcairo) and NAME.svg; `gnuplot NAME.gp` in that directory redraws both.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace skillseq::bench {

/// One curve: columns (1-based) of its mean and standard deviation in the CSV;
/// drawn as a line with a translucent ±1 std band.
struct PlotSeries {
  std::string label;
  int mean_col{2};
  int std_col{3};
};

struct PlotPanel {
  std::string title;
  std::string ylabel;
  std::vector<PlotSeries> series;
  double ymin{0.0}, ymax{0.0};  ///< ymin == ymax: autoscale.
  /// The quantity's own range: bands are clipped to it (a success rate's
  /// mean + std can pass 1, a count's mean - std can pass 0); NaN = open.
  double band_min{std::numeric_limits<double>::quiet_NaN()};
  double band_max{std::numeric_limits<double>::quiet_NaN()};
};

struct PlotFigure {
  std::string name;      ///< fig4 -> fig4.gp, fig4.png, fig4.svg
  std::string data;      ///< CSV file name (same directory), header on line 1
  std::string title;
  std::string xlabel{"environment steps"};
  int rows{1}, cols{1};  ///< Panel layout.
  std::vector<PlotPanel> panels;
};

/// Writes DIR/NAME.gp.
void writePlotScript(const std::string& dir, const PlotFigure& figure);

/// Runs `gnuplot NAME.gp` in DIR; false (and a note on stderr) if gnuplot is
/// missing or fails. Never throws.
bool runGnuplot(const std::string& dir, const std::string& name);

}  // namespace skillseq::bench
