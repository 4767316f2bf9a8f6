#!/usr/bin/env bash
# Downloads public TUM RGB-D sequences (Sturm et al., IROS 2012; CC BY 4.0) for users with a network,
# unpacks them, and verifies them against tum_checksums.sha256: the SHA-256 of each sequence's complete
# groundtruth.txt and of some of its images, taken from the byte-identical copies in ../shared/datasets
# (their SOURCE.txt). A mismatch stops with an error; a sequence with no recorded sums (fr3/cabinet: the
# shared copy is re-encoded) is downloaded with a warning that it is unverified.
#
# usage: datasets/download_tum.sh [DEST] [SEQUENCE ...]
#   DEST      default: ../shared/datasets/tum_downloads (point RGBD_BENCH_DATA at it)
#   SEQUENCE  e.g. rgbd_dataset_freiburg1_xyz (default: freiburg1_xyz freiburg1_desk freiburg3_cabinet)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
dest="${1:-$here/../../shared/datasets/tum_downloads}"
shift || true
seqs=("$@")
[ ${#seqs[@]} -gt 0 ] || seqs=(rgbd_dataset_freiburg1_xyz rgbd_dataset_freiburg1_desk rgbd_dataset_freiburg3_cabinet)
base="https://cvg.cit.tum.de/rgbd/dataset"
mkdir -p "$dest"
for seq in "${seqs[@]}"; do
  cam="$(echo "$seq" | sed -E 's/.*(freiburg[0-9]).*/\1/')"
  if [ ! -d "$dest/$seq" ]; then
    echo "downloading $seq"
    curl -fL --retry 3 -o "$dest/$seq.tgz.part" "$base/$cam/$seq.tgz"
    mv "$dest/$seq.tgz.part" "$dest/$seq.tgz"
    tar -xzf "$dest/$seq.tgz" -C "$dest"
    rm -f "$dest/$seq.tgz"
  fi
  n=0
  while read -r sum file; do
    case "$file" in "$seq"/*) ;; *) continue ;; esac
    echo "$sum  $dest/$file" | sha256sum --check --quiet - || { echo "checksum mismatch: $dest/$file" >&2; exit 1; }
    n=$((n + 1))
  done < <(grep -v '^#' "$here/tum_checksums.sha256")
  [ "$n" -gt 0 ] || echo "warning: no checksums recorded for $seq; not verified" >&2
  echo "$seq: $n files verified"
done
