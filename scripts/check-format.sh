#!/usr/bin/env bash
# Fails listing the sources clang-format (the repository's .clang-format) would change.
set -euo pipefail
cd "$(dirname "$0")/.."
format=${CLANG_FORMAT:-clang-format}
unformatted=()
while IFS= read -r file; do
  "$format" --dry-run -Werror "$file" > /dev/null 2>&1 || unformatted+=("$file")
done < <(git ls-files '*.c' '*.h' '*.cpp' '*.hpp' | grep -v '^tests/fuzz/corpus/')
if (( ${#unformatted[@]} )); then
  echo "not formatted with .clang-format (run: clang-format -i FILE):"
  printf '  %s\n' "${unformatted[@]}"
  exit 1
fi
echo "ok: every source is formatted"
