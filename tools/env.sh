# Sourced by tools/flowsim and tools/test: build against the venv's resolved path and share one
# target directory between clones, so that a fresh clone (CI) reuses compiled dependencies.
# A plain `cargo build` in a checkout uses .cargo/config.toml and ./target instead.
# shellcheck source=tools/pins.sh
source "$(dirname "${BASH_SOURCE[0]}")/pins.sh"
export LIBTORCH="$FLOWSIM_VENV_CACHED/lib/python3.11/site-packages/torch"
export PYO3_PYTHON="$FLOWSIM_VENV_CACHED/bin/python"
export CARGO_TARGET_DIR="${FLOWSIM_TARGET_DIR:-$FLOWSIM_CACHE/target}"
# Keep the rerun viewer's first-run notice and usage reports out of test output.
export RERUN_ANALYTICS=0
