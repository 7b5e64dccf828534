#!/usr/bin/env bash
# The npm packages the tests use as independent oracles (tests/node/package.json, pinned with its
# lockfile): Node.js and npm from Debian when missing, then `npm ci` into tests/node/node_modules.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "install-node-tools: installing nodejs npm"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends nodejs npm
fi
cd "$top/tests/node"
# node_modules/.sonoservo-lock: the lockfile the last `npm ci` installed.
if cmp -s package-lock.json node_modules/.sonoservo-lock 2> /dev/null; then
  echo "install-node-tools: tests/node up to date"
  exit 0
fi
npm ci --no-audit --no-fund --loglevel=error
cp package-lock.json node_modules/.sonoservo-lock
