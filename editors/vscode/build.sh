#!/usr/bin/env bash
# Build the VS Code extension: install its npm dependencies (from package-lock.json when present), type-check and
# compile with tsc, bundle with esbuild (the .vsix then needs no node_modules), and package with @vscode/vsce.
# Output: editors/vscode/rapidlint.vsix.
set -euo pipefail
cd "$(dirname "$0")"
if [ -f package-lock.json ]; then
  npm ci --no-audit --no-fund
else
  npm install --no-audit --no-fund
fi
npx tsc -p ./ --noEmit
npx esbuild src/extension.ts --bundle --platform=node --format=cjs --target=node18 \
  --minify --external:vscode --outfile=out/extension.js
npx vsce package --no-dependencies --allow-missing-repository -o rapidlint.vsix
ls -l rapidlint.vsix
