// The git revision the library was built from (read at build time), or "unknown".
#pragma once

#include <string>

namespace skillseq::learning {

std::string gitRevision();

}  // namespace skillseq::learning
