#include "learning/history.h"

#include "world/error.h"

namespace skillseq::learning {

History extendHistory(const History& h, SkillIndex skill, int n, int num_skills, bool finished) {
  History out = h;
  out.push_back(static_cast<char>('0' + skill + (finished ? num_skills : 0)));
  if (n > 0 && static_cast<int>(out.size()) > n) out.erase(0, out.size() - static_cast<std::size_t>(n));
  return out;
}

std::string describeHistory(const History& h, const std::vector<std::string>& names) {
  if (h.empty()) return "<start>";
  const int num_skills = static_cast<int>(names.size());
  std::string out;
  for (char c : h) {
    if (!out.empty()) out += '>';
    const int k = c - '0';
    out += names[static_cast<std::size_t>(k % num_skills)];
    if (k >= num_skills) out += '+';
  }
  return out;
}

History parseHistory(std::string_view text, int num_skills) {
  if (text == "-") return {};
  for (char c : text)
    if (c < '0' || c >= '0' + 2 * num_skills) throw Error("bad history token '" + std::string(text) + "'");
  return History(text);
}

std::string historyToken(const History& h) { return h.empty() ? "-" : h; }

}  // namespace skillseq::learning
