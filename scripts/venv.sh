#!/usr/bin/env bash
# The checkout's own virtual environment, .venv/, which scripts/app.sh and scripts/test.sh source.
# The OS's python3 may be externally managed (PEP 668: Debian 12+, Ubuntu 23.04+, Fedora 38+,
# Homebrew) and refuse pip installs, so the package and its extras are installed here instead,
# never into that interpreter. `bash scripts/venv.sh EXTRA` sets it up with one extra (e.g. serve).

VENV_CHECKOUT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV_DIR="$VENV_CHECKOUT/.venv"
VENV_PYTHON="$VENV_DIR/bin/python"
# pyproject.toml's checksum when the venv was last installed, then the extras installed since ("[]" for none).
VENV_STAMP="$VENV_DIR/installed-extras"

venv_create() {
    if "$VENV_PYTHON" -c "" 2>/dev/null; then return 0; fi
    if ! python3 -c "import ensurepip, venv" 2>/dev/null; then
        # Debian and Ubuntu ship venv's pip bootstrap apart from python3.
        if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
            apt-get update -qq
            DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >/dev/null
        else
            echo "error: $(command -v python3) cannot create a virtual environment (no venv/ensurepip module)." >&2
            echo "Install it, e.g. on Debian or Ubuntu: sudo apt-get install python3-venv" >&2
            return 1
        fi
    fi
    python3 -m venv --clear "$VENV_DIR"  # --clear: a half-made or broken .venv/ is made anew
}

# Installs the checkout, editable, with an extra of pyproject.toml ("" for none) into the venv;
# skips pip (seconds, even with nothing to do) when that was done since pyproject.toml last changed.
venv_install() {
    local extra="${1:-}" checksum
    venv_create
    checksum="$(cksum <"$VENV_CHECKOUT/pyproject.toml")"
    if [ -f "$VENV_STAMP" ] && [ "$(head -n 1 "$VENV_STAMP")" = "$checksum" ]; then
        if grep -qxF "[$extra]" "$VENV_STAMP"; then return 0; fi
    else
        rm -f "$VENV_STAMP"
    fi
    "$VENV_PYTHON" -m pip install --quiet --disable-pip-version-check -e "$VENV_CHECKOUT${extra:+[$extra]}"
    if [ ! -f "$VENV_STAMP" ]; then echo "$checksum" >"$VENV_STAMP"; fi
    printf '[]\n[%s]\n' "$extra" >>"$VENV_STAMP"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    set -euo pipefail
    venv_install "${1:-}"
fi
