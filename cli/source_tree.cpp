#include "cli/source_tree.hpp"

#ifndef SPRINGBOK_SOURCE_DIR
#error "SPRINGBOK_SOURCE_DIR must name the source tree (set in cli/CMakeLists.txt)"
#endif

namespace springbok {

std::filesystem::path source_tree() { return SPRINGBOK_SOURCE_DIR; }

}  // namespace springbok
