#!/usr/bin/env bash
# Refresh constraints.txt, the lock that .ci/run installs with.
#
# It installs '.[all]' unpinned into a fresh virtualenv (so it takes the newest versions pyproject.toml's ranges
# allow today), upgrades pip and setuptools within the ranges the project builds with, runs the test suite there,
# and only if the suite passes writes every installed distribution's exact version to constraints.txt.
# Review the diff, then commit it together with any code change it needed.
#
#   bash scripts/refresh-constraints.sh            # refresh and test
#   KEEP_VENV=1 bash scripts/refresh-constraints.sh  # keep the virtualenv (printed at the end) for inspection
set -euo pipefail
cd "$(dirname "$0")/.."

venv=$(mktemp -d)/venv
python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --upgrade pip
# setuptools within the build-system range of pyproject.toml: the version recorded here is the one
# `--build-constraint` gives the isolated build of the editable install in .ci/run.
"$venv/bin/python" -m pip install --quiet --upgrade 'setuptools>=68,<85'
"$venv/bin/python" -m pip install --quiet -e '.[all]'
"$venv/bin/python" -m pytest -q -x

{
  echo "# The exact versions .ci/run installs (pip -c / --build-constraint). Made by scripts/refresh-constraints.sh"
  echo "# on $(date -u +%Y-%m-%d) with Python $("$venv/bin/python" -c 'import platform; print(platform.python_version())'); the suite passed with them."
  "$venv/bin/python" -m pip freeze --all --exclude-editable | LC_ALL=C sort -f
} > constraints.txt
echo "constraints.txt written ($(grep -vc '^#' constraints.txt) pins)"
if [ -n "${KEEP_VENV:-}" ]; then echo "virtualenv kept: $venv"; else rm -rf "$(dirname "$venv")"; fi
