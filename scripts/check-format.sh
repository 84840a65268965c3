#!/usr/bin/env bash
# Fails when a C++ source differs from its clang-format rendering (.clang-format); prints the files.
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror
echo "format: every C++ source matches .clang-format"
