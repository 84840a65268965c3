#!/usr/bin/env bash
# The Python tests (docs/python.md): pytest on tests/python with the built package first on the
# path. pytest's exit code 5, no test collected, is a failure here: the tests went missing.
#
# usage: tests/python/run.sh PYTHON PACKAGE_DIR CMCL [pytest options]
set -euo pipefail
if [[ $# -lt 3 ]]; then
  echo "usage: $0 PYTHON PACKAGE_DIR CMCL [pytest options]" >&2
  exit 2
fi
python=$1 package=$2 binary=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
export PYTHONPATH="$package${PYTHONPATH:+:$PYTHONPATH}" CMCL_BINARY="$binary" CMCL_BUILD_DIR="${CMCL_BUILD_DIR:-$(dirname "$package")}" PYTHONDONTWRITEBYTECODE=1
status=0
"$python" -m pytest -q -p no:cacheprovider "$here" "$@" || status=$?
if ((status == 5)); then
  echo "tests/python: pytest collected no test" >&2
  exit 1
fi
exit "$status"
