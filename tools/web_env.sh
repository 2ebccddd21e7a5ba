#!/usr/bin/env bash
# Installs the npm packages of web/package.json (three.js, esbuild, playwright-core, pngjs; versions pinned by
# web/package-lock.json) into a folder of the build tree, for heeltoe view's page (apps/CMakeLists.txt bundles it)
# and its browser test. Runs `npm ci` only when the lock file changed since the last install.
#   tools/web_env.sh [folder]      (default: build/web; the packages land in <folder>/node_modules)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
web="${1:-$here/build/web}"
mkdir -p "$web"
web="$(cd "$web" && pwd)"
if cmp -s "$here/web/package-lock.json" "$web/package-lock.json" && [ -f "$web/node_modules/three/package.json" ] &&
   [ -f "$web/node_modules/esbuild/package.json" ]; then
  exit 0
fi
cp "$here/web/package.json" "$here/web/package-lock.json" "$web/"
echo "web_env: npm ci in $web" >&2
# esbuild's install script only checks its binary, which comes in the package @esbuild/linux-x64: none is needed.
(cd "$web" && npm ci --no-audit --no-fund --ignore-scripts --loglevel=error >&2)
node -e "require('$web/node_modules/esbuild').buildSync({stdin: {contents: ''}, write: false})" >&2
