// Text output shared by the bench: numbers, CSV cells, whole files written atomically.
#pragma once

#include <string>

namespace skillseq::bench {

/// `v` with `significant` digits (printf %g); "n/a" for NaN.
std::string formatG(double v, int significant = 4);

/// A CSV cell: quoted (quotes doubled) when it holds a comma, a quote or a newline.
std::string csvCell(const std::string& s);

/// Writes `text` to `path` whole or not at all (a temporary file renamed over
/// it), leaving it alone if it already holds exactly `text`. @throws Error.
void writeText(const std::string& path, const std::string& text);

}  // namespace skillseq::bench
