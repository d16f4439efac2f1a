// Text output shared by the bench (report_text.h).
#include "bench/report/report_text.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "world/error.h"

namespace skillseq::bench {

std::string formatG(double v, int significant) {
  if (std::isnan(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void writeText(const std::string& path, const std::string& text) {
  // Unchanged files are left alone (a resumed compare rewrites the same bytes).
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::stringstream ss;
      ss << in.rdbuf();
      if (ss.str() == text) return;
    }
  }
  // Whole or not at all, under a name of this process's own: another compare
  // or sweep on the same OUT may be reading or writing the same file.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw Error(tmp + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace skillseq::bench
