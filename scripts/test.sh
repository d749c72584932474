#!/usr/bin/env bash
# Installs everything the tests need on a fresh machine, then runs the whole suite:
# lint (ruff, and ESLint for the page's scripts), library tests and real-browser tests in
# Debian's headless Chromium.
# This is the README's test command; .ci/run calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/venv.sh
venv_install test

apt_install() {  # Debian packages, as root or through sudo
    local sudo=""
    if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
    $sudo apt-get update -qq
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null
}
if ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1; then
    # Browser tests need Debian's Chromium and its driver; a test tool's own browser download fails here.
    apt_install chromium chromium-driver
fi
if ! command -v npm >/dev/null 2>&1; then
    # The page's scripts are linted with ESLint, which runs on Node.js.
    apt_install nodejs npm
fi
# Keep Selenium Manager off the network: use the Debian driver.
export SE_CHROMEDRIVER="${SE_CHROMEDRIVER:-$(command -v chromedriver)}"
export SE_AVOID_STATS=true

# The page's scripts: ESLint at the versions package-lock.json pins (eslint.config.mjs).
npm ci --no-audit --no-fund --silent
npx --no-install eslint assets

"$VENV_PYTHON" -m ruff check .
"$VENV_PYTHON" -m ruff format --check .
# One worker per core, each taking whole modules (a module shares its browser and server):
# the browser tests mostly wait on Chromium and the server, so two cores run two modules at once.
"$VENV_PYTHON" -m pytest -n "${RIDE_LAB_TEST_WORKERS:-auto}" --dist loadfile "$@"
