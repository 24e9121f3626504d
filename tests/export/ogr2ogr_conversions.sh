#!/usr/bin/env bash
# The ogr2ogr commands docs/outputs.md gives for turning the GeoJSON and KML exports into GPX
# and Shapefiles, run exactly as written there (read from the file) on a flight with every kind
# of feature (path, nodes, a drifting target, fixed and moving zones, the recovery point), and
# the feature count of every file they make checked with ogrinfo.
#
#   ogr2ogr_conversions.sh ICEPLAN SOURCE_DIR
#
# Exits 77 (ctest's SKIP_RETURN_CODE) when ogr2ogr or ogrinfo is not installed (gdal-bin).
set -euo pipefail

iceplan=$1
source_dir=$2
python=${ICEPLAN_PYTHON:-python3}
docs="$source_dir/docs/outputs.md"

if ! command -v ogr2ogr >/dev/null || ! command -v ogrinfo >/dev/null; then
  echo "skipped: ogr2ogr and ogrinfo are not installed (Debian package gdal-bin)"
  exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/iceplan_ogr2ogr.XXXXXX")
trap 'rm -rf "$work"' EXIT

# The fixture: the online flight (31 samples, a drifting target) with the zones and recovery.
plan="$work/plan"
cp -r "$source_dir/tests/data/export/flown" "$plan"
"$python" - "$plan/summary.json" "$source_dir/tests/data/export/zones_vessel_recovery.json" <<'EOF'
import json, sys
summary_path, zones_path = sys.argv[1], sys.argv[2]
with open(summary_path, encoding="utf-8") as f:
    summary = json.load(f)
with open(zones_path, encoding="utf-8") as f:
    summary.update(json.load(f))
with open(summary_path, "w", encoding="utf-8") as f:
    json.dump(summary, f, indent=2)
EOF
"$iceplan" export "$plan" --format geojson >/dev/null
"$iceplan" export "$plan" --format kml >/dev/null

# The ogr2ogr lines of the code block after each marker comment, block by block.
extract_block() {  # N: the Nth marked block (1-based)
  awk -v wanted="$1" '
    /ogr2ogr_conversions.sh runs the ogr2ogr lines of the next block/ { marked++; next }
    marked == wanted && /^```sh/ { inside = 1; next }
    inside && /^```/ { exit }
    inside && /^ogr2ogr / { print }
  ' "$docs"
}

# file  layer  geometry  features, for the flight above.
expected="
mission_points.gpx waypoints Point 33
mission_tracks.gpx tracks Multi_Line_String 6
mission_path.shp mission_path Line_String 1
mission_node.shp mission_node Point 31
mission_target.shp mission_target Point 1
mission_target_track.shp mission_target_track Line_String 1
mission_zone.shp mission_zone Polygon 4
mission_recovery.shp mission_recovery Point 1
"

failures=0
fail() {
  echo "FAILED: $*"
  failures=$((failures + 1))
}

# The geometry type and feature count ogrinfo reports for LAYER of FILE: "TYPE COUNT" (awk
# reads to the end: an early exit would cut ogrinfo's pipe and fail the pipeline).
layer_summary() {
  local report
  report=$(ogrinfo -so -al "$1" 2>&1) || { echo "ogrinfo failed: $report"; return; }
  awk -v layer="$2" '
    /^Layer name: / { current = substr($0, 13) }
    current == layer && /^Geometry: / { geometry = substr($0, 11); gsub(/ /, "_", geometry) }
    current == layer && /^Feature Count: / && !found { summary = geometry " " $3; found = 1 }
    END { print summary }
  ' <<<"$report"
}

check_block() {  # N SOURCE_FILE
  local block=$1 source=$2
  local dir="$work/block$block"
  mkdir "$dir"
  cp "$plan/$source" "$dir/"
  local commands
  commands=$(extract_block "$block")
  local lines
  lines=$(printf '%s\n' "$commands" | grep -c '^ogr2ogr ' || true)
  if [ "$lines" -ne 8 ]; then
    fail "block $block of $docs: expected 8 ogr2ogr lines, found $lines"
    return
  fi
  if printf '%s\n' "$commands" | grep -v -q -- " $source "; then
    fail "block $block: every line should convert $source"
  fi
  echo "== block $block ($source):"
  printf '%s\n' "$commands"
  if ! (cd "$dir" && bash -euo pipefail -c "$commands") >"$dir.log" 2>&1; then
    fail "block $block: an ogr2ogr line failed:"
    cat "$dir.log"
    return
  fi
  while read -r file layer geometry features; do
    [ -n "$file" ] || continue
    if [ ! -f "$dir/$file" ]; then
      fail "block $block: $file was not written"
      continue
    fi
    local got
    got=$(layer_summary "$dir/$file" "$layer")
    if [ "$got" != "$geometry $features" ]; then
      fail "block $block: $file layer $layer: expected '$geometry $features', got '$got'"
    else
      echo "ok: $file: $layer, $features x $geometry"
    fi
  done <<<"$expected"
  # Every file the block made is one checked above.
  for made in "$dir"/*.gpx "$dir"/*.shp; do
    grep -q "^$(basename "$made") " <<<"$expected" || fail "block $block: unchecked output $made"
  done
}

check_block 1 mission.geojson
check_block 2 mission.kml

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "every ogr2ogr command of docs/outputs.md works and gives the expected features"
