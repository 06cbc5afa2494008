// Where the scripts the commands hand work to live: the source tree this
// binary was built from (viewer/, study/, evolution/, launch/configs/).
#pragma once

#include <filesystem>

namespace springbok {

std::filesystem::path source_tree();

}  // namespace springbok
