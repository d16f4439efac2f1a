// The git revision the library was built from (read at build time), or "unknown".
#pragma once

#include <string>

namespace skillseq::learning {

std::string gitRevision();
/// True if the tree had uncommitted changes to tracked files when the library was built.
bool gitDirty();

}  // namespace skillseq::learning
