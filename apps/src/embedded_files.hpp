#pragma once
// Files of papers/liu2020 compiled into the executable (apps/CMakeLists.txt), so that `acda reproduce`
// needs no source tree at run time.
#include <string_view>

namespace acda::app {

std::string_view published_toml();  ///< papers/liu2020/published.toml
std::string_view plot_script();     ///< papers/liu2020/plot_figures.py

}  // namespace acda::app
