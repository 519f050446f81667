#!/usr/bin/env bash
# Sets up, builds, and runs the main job on the built-in default input,
# Schneiders' pyramid: its topology and hexability, its chords (dual cycles)
# and self-intersection types, a certified hex mesh bounded exactly by it
# (hexcomb mesh: 48 hexes, 4 placed by the search and 44 a stored mesh of the
# grown database, as its output says), the guaranteed linear construction of
# the same surface (the bare templates: 64 hexes per quad), the paper's method
# (the arrangement strategy: its 24-chord's surface composed by a pair of
# base points of identical type), the paper's 20-hex arrangement (Table 1)
# repaired by cylinder insertion (pillowing), and the certificate of each.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
pyramid=corpus/named/schneiders_pyramid.obj
./build/hexcomb info "$pyramid"
./build/hexcomb chords "$pyramid"
./build/hexcomb mesh "$pyramid" -o build/schneiders_pyramid.vtk
./build/hexcomb check build/schneiders_pyramid.vtk
./build/hexcomb mesh "$pyramid" --strategy construct -o build/schneiders_pyramid_construct.vtk
./build/hexcomb check build/schneiders_pyramid_construct.vtk
./build/hexcomb mesh "$pyramid" --strategy arrangement -o build/schneiders_pyramid_arrangement.vtk
./build/hexcomb check build/schneiders_pyramid_arrangement.vtk
./build/hexcomb repair corpus/named/suzuki2005_table1_20hex.nas --boundary corpus/named/suzuki2005_table1_boundary.txt \
  -o build/schneiders_pyramid_table1.vtk
./build/hexcomb check build/schneiders_pyramid_table1.vtk
