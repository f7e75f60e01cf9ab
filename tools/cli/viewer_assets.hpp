// The files of the replay page, embedded at build time (tools/viewer/embed_assets.cmake):
// the page template, its script and the three.js modules of the pinned npm package.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace hriprox::cli {

struct ViewerAsset {
  std::string_view name;                    // "viewer.html", "three.core.js", ...
  std::span<const std::string_view> parts;  // the text, in pieces
  std::string text() const {
    std::string s;
    for (std::string_view p : parts) s += p;
    return s;
  }
};

// Empty when hriprox was built without the page (-DHRIPROX_VIEWER=OFF).
std::span<const ViewerAsset> viewerAssets();
extern const std::string_view kThreeVersion;  // of the embedded three.js, "" without the page

}  // namespace hriprox::cli
