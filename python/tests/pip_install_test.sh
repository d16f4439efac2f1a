#!/bin/bash
# `pip install ./python` as a user meets it: the wheel built by scikit-build-core
# (python/pyproject.toml) installed into a fresh virtual environment, then
# `import skillseq; skillseq.TaskEnv()` from another directory, with no
# PYTHONPATH and no SKILLSEQ_DATA: the package, its extension and its data/
# copy must all come from the venv. The fresh venv sees Debian's numpy (and no
# gymnasium: the package must work without it).
# The wheel is built without build isolation by PYTHON (the venv of make deps,
# which has the pinned scikit-build-core), so the test needs no network; its
# CMake build tree stays in WORK/build, so a rerun rebuilds only what changed.
# Usage: pip_install_test.sh PYTHON SOURCE_DIR WORK_DIR
set -euo pipefail
py=${1:?python}; src=${2:?source dir}; work=${3:?work dir}
if ! "$py" -c "import scikit_build_core" 2>/dev/null; then
  echo "pip_install_test: $py has no scikit-build-core (make deps installs python/requirements-test.txt)"
  exit 1
fi
mkdir -p "$work"
rm -rf "$work/wheels" "$work/venv" "$work/elsewhere"
t0=$(date +%s)
# Make on every machine (ninja may or may not be installed; the kept build tree must not switch).
CMAKE_GENERATOR="Unix Makefiles" CMAKE_BUILD_PARALLEL_LEVEL=2 "$py" -m pip wheel -q --no-build-isolation --no-deps --disable-pip-version-check \
  -w "$work/wheels" --config-settings=build-dir="$work/build" "$src/python"
wheel=$(ls "$work"/wheels/skillseq-*.whl)
echo "pip_install_test: built $(basename "$wheel") in $(( $(date +%s) - t0 )) s"
# What the wheel holds: the package, the extension and the data files.
"$py" - "$wheel" <<'PY'
import sys, zipfile
names = zipfile.ZipFile(sys.argv[1]).namelist()
need = ["skillseq/__init__.py", "skillseq/wrappers.py", "skillseq/data/task.yaml", "skillseq/data/scenes/drawer.yaml",
        "skillseq/data/robots/baxter/baxter_right_arm.urdf"]
missing = [n for n in need if n not in names]
assert not missing, f"wheel lacks {missing}"
assert any(n.startswith("skillseq/_skillseq.") and n.endswith(".so") for n in names), "wheel lacks the extension"
PY
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
"$work/venv/bin/python" -m pip install -q --no-index --no-deps --disable-pip-version-check "$wheel"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
env -u PYTHONPATH -u SKILLSEQ_DATA -u SKILLSEQ_CLI -u SKILLSEQ_REPLAY "$work/venv/bin/python" - "$work/venv" <<'PY'
import os, sys
import skillseq
venv = os.path.realpath(sys.argv[1])
inside = lambda p: os.path.realpath(p).startswith(venv + os.sep)
assert inside(skillseq.__file__), skillseq.__file__
assert inside(skillseq._skillseq.__file__), skillseq._skillseq.__file__
assert inside(skillseq.data_dir()) and inside(skillseq.default_task_path()), skillseq.data_dir()
env = skillseq.TaskEnv()
obs, info = env.reset(seed=1)
done = False
while not done:
    obs, reward, terminated, truncated, info = env.step(env.expert_action())
    done = terminated or truncated
assert info["stage"] == 4, info
assert skillseq.register_envs() == []  # no gymnasium in this venv: nothing to register
print(f"pip_install_test: import skillseq from {os.getcwd()}: {skillseq.__file__}, data {skillseq.data_dir()}; "
      f"expert episode of seed 1 reached stage {info['stage']}")
PY
