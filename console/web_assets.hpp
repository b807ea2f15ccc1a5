#pragma once
// The console's page (console/web/), built into the program (web_assets.cmake) so that vtr
// serves it with nothing to install beside it and nothing fetched from the internet: a robot
// has none.
#include <string_view>
#include <vector>

namespace vtr::console {

struct WebAsset {
  const char* path;  ///< "/", "/console.js", ...
  const char* mime;
  std::string_view content;
};

const std::vector<WebAsset>& webAssets();

}  // namespace vtr::console
