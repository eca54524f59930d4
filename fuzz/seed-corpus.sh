#!/usr/bin/env bash
# Seed the libFuzzer corpora from the repository's bundled files (the same
# files as the mutation tests inside `cargo test`). Run from fuzz/.
set -euo pipefail
cd "$(dirname "$0")"
root=..
mkdir -p corpus/numeric_table corpus/gdf corpus/nemoh corpus/stl corpus/wamit_1
cp "$root"/examples/data/*.csv "$root"/crates/moorsim-strip/tests/data/*.csv corpus/numeric_table/
cp "$root"/crates/moorsim-mesh/tests/data/*.gdf corpus/gdf/
cp "$root"/crates/moorsim-mesh/tests/data/*.dat corpus/nemoh/
# STL and WAMIT seeds: a minimal ASCII and binary STL triangle, a two-row .1 file.
printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' > corpus/stl/triangle-ascii.stl
{ head -c 80 /dev/zero; printf '\001\000\000\000'           # header, 1 triangle
  head -c 12 /dev/zero                                        # normal
  head -c 12 /dev/zero                                        # (0, 0, 0)
  printf '\000\000\200\077'; head -c 8 /dev/zero               # (1, 0, 0)
  head -c 4 /dev/zero; printf '\000\000\200\077'; head -c 4 /dev/zero  # (0, 1, 0)
  head -c 2 /dev/zero; } > corpus/stl/triangle-binary.stl     # attribute bytes
printf '  6.283185E+00     1     1   1.000000E+00   2.000000E-01\n -1.000000E+00     3     3   5.000000E-01\n' > corpus/wamit_1/two-rows.1
echo "corpora seeded under fuzz/corpus/"
