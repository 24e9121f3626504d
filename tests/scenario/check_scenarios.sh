#!/usr/bin/env bash
# Every scenario shipped under scenarios/ passes `iceplan check` (manifests and sweep files
# are not scenarios and are skipped).
set -u
cli="$1"
root="$2"
failed=0
count=0
while IFS= read -r file; do
  case "$(basename "$file")" in manifest.yaml | *.sweep.yaml) continue ;; esac
  count=$((count + 1))
  if ! out=$("$cli" check "$file" 2>&1); then
    echo "FAIL: $file: $out"
    failed=$((failed + 1))
  fi
done < <(find "$root/scenarios" -name '*.yaml' | sort)
echo "checked $count scenario files, $failed failed"
[ "$count" -gt 0 ] && [ "$failed" -eq 0 ]
