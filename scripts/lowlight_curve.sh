#!/usr/bin/env bash
# Paper 001's low-light table as a curve: landmark localisation success and error against the
# light level, for the Kinect model's colour camera (auto exposure: longer exposure, then gain; shot and
# read noise), with and without micp's contrast stretch (normalise_contrast). Paper 001's robot set-up:
# 4.8 m room, 24 posters 0.8 m high, robot path, 30 frames, seed 1 (a tune seed: this is a curve of the
# model, no value is chosen from it).
#   bash scripts/lowlight_curve.sh [OUT]   (default results/lowlight; ~2 min on 2 cores)
set -euo pipefail
out=${1:-results/lowlight}
bench=${RGBD_BENCH:-build/rgbd-bench}
mkdir -p "$out/data"
tmp=$(mktemp)
echo "lighting,exposure_note,normalise_contrast,frames,localised,mean_error_cm" > "$tmp"
for light in 1 0.5 0.25 0.12 0.06 0.03; do
  data="$out/data/light_$light"
  "$bench" generate --output "$data" --scene room-4.8x4.8 --sensor kinect --trajectory robot --frames 30 --seed 1 \
    --landmarks 24 --landmark-height 0.8 --boxes 4 --free-boxes 2 --lighting "$light" >/dev/null
  for stretch in true false; do
    "$bench" localise "$data" --param normalise_contrast=$stretch --summary "$tmp.summary" >/dev/null
    IFS=, read -r frames localised err_m < <(tail -n 1 "$tmp.summary")
    err=$(awk -v e="$err_m" 'BEGIN { if (e == "") print ""; else printf "%.1f", 100 * e }')
    echo "$light,auto,$stretch,$frames,$localised,$err" >> "$tmp"
  done
done
rm -f "$tmp.summary"
mv "$tmp" "$out/lowlight.csv"
{
  echo "# Paper 001 low light as a curve (scripts/lowlight_curve.sh)"
  echo
  echo "Landmark localisation (>= 3 posters recognised, position by trilateration) on 30 robot frames, Kinect model,"
  echo "auto exposure 8 ms at light 1, up to 30 ms, then gain up to 16x. Error: mean over localised frames."
  echo
  echo "| light | exposure [ms] | gain | localised, stretch | error [cm], stretch | localised, no stretch | error [cm], no stretch |"
  echo "|---:|---:|---:|---:|---:|---:|---:|"
  for light in 1 0.5 0.25 0.12 0.06 0.03; do
    exp=$(awk -v L="$light" 'BEGIN{e=0.008/L; if(e>0.03)e=0.03; g=0.008/(L*e); if(g<1)g=1; if(g>16)g=16; printf "%.1f | %.2f", e*1000, g}')
    on=$(awk -F, -v L="$light" '$1==L && $3=="true" {printf "%s / %s | %s", $5, $4, $6}' "$out/lowlight.csv")
    off=$(awk -F, -v L="$light" '$1==L && $3=="false" {printf "%s / %s | %s", $5, $4, $6}' "$out/lowlight.csv")
    echo "| $light | $exp | $on | $off |"
  done
} > "$out/lowlight.md.tmp"
mv "$out/lowlight.md.tmp" "$out/lowlight.md"
echo "wrote $out/lowlight.md"
