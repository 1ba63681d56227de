#!/usr/bin/env bash
# Installs the viewer's npm packages at the versions tools/viewer/package-lock.json pins
# (three.js, and for the tests esbuild, puppeteer-core, gltf-validator, ajv and pngjs) and
# bundles the viewer into tools/viewer/dist, which `gcd view` copies. Node.js, npm and
# Chromium come from Debian (scripts/install_dependencies.sh --viewer). Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/../tools/viewer"
npm ci --no-audit --no-fund --loglevel=error
npm run --silent build > /dev/null 2>&1 || npm run build
echo "install_viewer: tools/viewer/dist/viewer.js bundled"
