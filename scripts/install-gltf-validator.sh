#!/usr/bin/env bash
# install-gltf-validator.sh: installs the Khronos glTF validator (npm package `gltf-validator`)
# into ${WRL_TOOLS_HOME:-$HOME/.cache/wrl-tools}/gltf-validator, for the glTF corpus test
# (crates/vrml-export/tests/gltf_validator.rs), which finds it there (or through
# WRL_GLTF_VALIDATOR=DIR) and prints SKIPPED when it is missing.
# Needs node and npm. Idempotent: does nothing when the package is already there.
set -euo pipefail
VERSION="${GLTF_VALIDATOR_VERSION:-2.0.0-dev.3.10}"
DIR="${WRL_TOOLS_HOME:-$HOME/.cache/wrl-tools}/gltf-validator"
command -v node >/dev/null || { echo "install-gltf-validator: node is not installed" >&2; exit 1; }
command -v npm >/dev/null || { echo "install-gltf-validator: npm is not installed" >&2; exit 1; }
if [ -f "$DIR/node_modules/gltf-validator/package.json" ]; then
  echo "install-gltf-validator: already in $DIR"
  exit 0
fi
mkdir -p "$DIR"
cd "$DIR"
[ -f package.json ] || echo '{ "name": "wrl-gltf-validator", "private": true }' > package.json
npm install --no-audit --no-fund --silent "gltf-validator@$VERSION"
node -e "require('gltf-validator'); console.log('install-gltf-validator: gltf-validator', require('gltf-validator/package.json').version, 'in $DIR')"
