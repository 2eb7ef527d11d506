# Sourced by tools/*: the pins and where the pinned venv lives. One place for both.
FLOWSIM_PINS=(eclipse-sumo==1.28.0 libsumo==1.28.0 torch==2.11.0 rerun-sdk==0.36.3 pyarrow==23.0.1)
FLOWSIM_CACHE=${FLOWSIM_CACHE:-$HOME/.cache/flowsim}
_flowsim_key=$(printf '%s ' "${FLOWSIM_PINS[@]}" py3.11 | sha256sum | cut -c1-12)
FLOWSIM_VENV_CACHED="$FLOWSIM_CACHE/venv-$_flowsim_key"
