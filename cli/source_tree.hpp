// Where the files the commands hand work to live (viewer/, study/,
// run/*.py, launch/configs/, scenes/): PREFIX/share/springbok/ when this
// binary is an installed PREFIX/bin/springbok (cmake --install), else the
// source tree this binary was built from.
#pragma once

#include <filesystem>
#include <string>

namespace springbok {

std::filesystem::path source_tree();

// "installed at PREFIX", or "build tree at BUILD, source SOURCE": for --version.
std::string install_line();

}  // namespace springbok
