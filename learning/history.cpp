#include "learning/history.h"

#include "world/error.h"

namespace skillseq::learning {

History extendHistory(const History& h, SkillId skill, int n, bool finished) {
  History out = h;
  out.push_back(static_cast<char>('0' + skillIndex(skill) + (finished ? kNumSkills : 0)));
  if (n > 0 && static_cast<int>(out.size()) > n) out.erase(0, out.size() - static_cast<std::size_t>(n));
  return out;
}

std::string describeHistory(const History& h) {
  if (h.empty()) return "<start>";
  std::string out;
  for (char c : h) {
    if (!out.empty()) out += '>';
    const int k = c - '0';
    out += skills::toString(skillAt(k % kNumSkills));
    if (k >= kNumSkills) out += '+';
  }
  return out;
}

History parseHistory(std::string_view text) {
  if (text == "-") return {};
  for (char c : text)
    if (c < '0' || c >= '0' + 2 * kNumSkills) throw Error("bad history token '" + std::string(text) + "'");
  return History(text);
}

std::string historyToken(const History& h) { return h.empty() ? "-" : h; }

}  // namespace skillseq::learning
