// The viewer's page, compiled into the command at build time from web/viewer (web/viewer/build.mjs writes
// viewer_assets.cpp into the build tree: the HTML template, the CSS, and the page's script with three.js bundled
// and minified by esbuild). Without the npm packages (tools/web_env.sh) the build writes a stub with kViewerBuilt
// false, and `heeltoe view` says how to set them up.
#pragma once

#include <cstddef>

namespace heeltoe::cli::assets {

extern const bool kViewerBuilt;
extern const char* const kViewerHtml;
extern const char* const kViewerCss;
// The script in parts (each below 64 KiB, the length every compiler must take for one string literal).
extern const char* const kViewerScript[];
extern const std::size_t kViewerScriptParts;

}  // namespace heeltoe::cli::assets
