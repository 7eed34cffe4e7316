#!/usr/bin/env bash
# Check both ends of the dependency ranges in pyproject.toml, and the built wheel. Not part of CI (it installs
# everything several times); run it before changing a range or cutting a release, and note the results.
#
#   scripts/check-ends.sh [floors] [newest] [wheel]    (default: all three)
#
# floors  a fresh venv with every dependency at the floor of its range (name==floor as pip constraints; what those
#         need is resolved normally), then the test suite.
# newest  a fresh venv with the newest versions the ranges allow (no lock, no constraints file), then the suite.
# wheel   `python -m build` → the wheel installed (not editable) with the exec extra into a clean venv → from
#         outside the source tree: `rapidlint check` on the bundled example (must exit 1 with its known findings)
#         and the execution tier on the seed cell (RL310 at release). Catches package data missing from the wheel.
#
# Environment: CHECK_ENDS_DIR (default: a new temporary directory) holds the venvs, logs and the wheel;
# PYTHON (default python3) makes the venvs; PYTEST_ARGS (default "-p no:randomly -rfE") go to pytest.
set -uo pipefail
cd "$(dirname "$0")/.."
REPO=$(pwd)
PYTHON=${PYTHON:-python3}
WORK=${CHECK_ENDS_DIR:-$(mktemp -d -t rapidlint-ends.XXXXXX)}
PYTEST_ARGS=${PYTEST_ARGS:-"-p no:randomly -rfE"}
mkdir -p "$WORK"
steps=("$@")
[ ${#steps[@]} -eq 0 ] && steps=(floors newest wheel)
status=0

say() { printf '%s\n' "check-ends: $*" >&2; }

fresh_venv() {  # fresh_venv DIR
  rm -rf "$1" && "$PYTHON" -m venv "$1" && "$1/bin/python" -m pip install --quiet --upgrade pip
}

suite() {  # suite NAME VENV: run the tests, keep the log, print the summary line
  local log="$WORK/$1-pytest.log"
  # shellcheck disable=SC2086
  (cd "$REPO" && "$2/bin/python" -m pytest $PYTEST_ARGS) >"$log" 2>&1
  local rc=$?
  say "$1: pytest exit $rc: $(grep -E '[0-9]+ (passed|failed)' "$log" | tail -1)"
  grep -E '^(FAILED|ERROR) ' "$log" | sed 's/^/check-ends:   /' >&2
  "$2/bin/python" -m pip freeze --exclude-editable >"$WORK/$1-freeze.txt"
  return $rc
}

for step in "${steps[@]}"; do
  case "$step" in
    floors)
      "$PYTHON" scripts/dependency_ends.py floors >"$WORK/floors.txt" || exit 2
      say "floors: $(tr '\n' ' ' <"$WORK/floors.txt")"
      fresh_venv "$WORK/floors" || exit 2
      missing=0
      while read -r req; do  # a floor that the index does not have for this Python is a wrong floor
        if ! "$WORK/floors/bin/python" -m pip install --dry-run --quiet --no-deps "$req" >/dev/null 2>&1; then
          say "floors: $req cannot be installed here; versions: $("$WORK/floors/bin/python" -m pip index versions \
            "${req%%==*}" 2>/dev/null | sed -n 's/^Available versions: //p' | cut -c1-120)"
          missing=1
        fi
      done <"$WORK/floors.txt"
      if [ $missing -eq 1 ]; then status=1; continue; fi
      if ! "$WORK/floors/bin/python" -m pip install --quiet -c "$WORK/floors.txt" -e "$REPO[all]" \
          >"$WORK/floors-install.log" 2>&1; then
        say "floors: the floors cannot be installed together (see $WORK/floors-install.log):"
        grep -E "^ERROR|requires|depends on" "$WORK/floors-install.log" | head -20 >&2
        status=1; continue
      fi
      suite floors "$WORK/floors" || status=1
      ;;
    newest)
      fresh_venv "$WORK/newest" || exit 2
      if ! "$WORK/newest/bin/python" -m pip install --quiet --upgrade -e "$REPO[all]" \
          >"$WORK/newest-install.log" 2>&1; then
        say "newest: install failed (see $WORK/newest-install.log)"; status=1; continue
      fi
      say "newest: $(grep -iE '^(lark|pluggy|pydantic|pyyaml|pin|python-fcl|trimesh|numpy|mcp|pytest)==' \
        <("$WORK/newest/bin/python" -m pip freeze) | tr '\n' ' ')"
      suite newest "$WORK/newest" || status=1
      ;;
    wheel)
      fresh_venv "$WORK/build" && "$WORK/build/bin/python" -m pip install --quiet build || exit 2
      rm -rf "$WORK/dist"
      if ! "$WORK/build/bin/python" -m build --wheel --outdir "$WORK/dist" "$REPO" >"$WORK/build.log" 2>&1; then
        say "wheel: python -m build failed (see $WORK/build.log)"; status=1; continue
      fi
      wheel=$(ls "$WORK"/dist/rapidlint-*.whl)
      fresh_venv "$WORK/wheel" || exit 2
      if ! "$WORK/wheel/bin/python" -m pip install --quiet "$wheel[exec]" >"$WORK/wheel-install.log" 2>&1; then
        say "wheel: install failed (see $WORK/wheel-install.log)"; status=1; continue
      fi
      out="$WORK/wheel-run"; mkdir -p "$out"
      # From a directory outside the source tree, so that only the installed wheel can be imported.
      (cd "$out" && "$WORK/wheel/bin/python" -c 'import rapidlint, sys; print(rapidlint.__file__)') >"$out/where.txt"
      if grep -q "^$REPO/" "$out/where.txt"; then
        say "wheel: rapidlint was imported from the source tree, not the wheel"; status=1
      fi
      (cd "$out" && "$WORK/wheel/bin/rapidlint" check --output-format concise \
        "$REPO/fixtures/examples/llm_generated.mod") >"$out/example.txt" 2>&1
      rc=$?
      if [ $rc -eq 1 ] && grep -q "RL223" "$out/example.txt" && grep -q "RL106" "$out/example.txt"; then
        say "wheel: example: exit 1, $(tail -2 "$out/example.txt" | head -1)"
      else
        say "wheel: example: exit $rc, unexpected output:"; cat "$out/example.txt" >&2; status=1
      fi
      (cd "$out" && "$WORK/wheel/bin/rapidlint" check --output-format concise --select RL3 \
        --cell "$REPO/fixtures/cells/seed_pick_place.yaml" \
        "$REPO/fixtures/programs/seed/green_release_offset.mod") >"$out/seed.txt" 2>&1
      rc=$?
      if [ $rc -eq 1 ] && grep -q "RL310" "$out/seed.txt"; then
        say "wheel: seed cell: exit 1, $(grep RL310 "$out/seed.txt" | head -1 | cut -c1-110)…"
      else
        say "wheel: seed cell: exit $rc, unexpected output:"; cat "$out/seed.txt" >&2; status=1
      fi
      ;;
    *) say "unknown step $step (floors, newest, wheel)"; exit 2 ;;
  esac
done
say "logs in $WORK; exit $status"
exit $status
