#!/usr/bin/env bash
# The README's first command: sets up the checkout's virtual environment (scripts/venv.sh) on a
# fresh machine, then starts the app. Arguments go to app.py, e.g. --port 8051 or --help.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/venv.sh
venv_install ""
exec "$VENV_PYTHON" app.py "$@"
