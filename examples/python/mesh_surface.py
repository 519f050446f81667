#!/usr/bin/env python3
"""Mesh a quad surface from Python and hand the result to meshio.

    python3 mesh_surface.py SURFACE OUTDIR

Reads SURFACE (any format hexcomb reads), says whether a hex mesh exists,
meshes it, writes OUTDIR/NAME.vtk (VTK legacy, which hexcomb reads back) and
OUTDIR/NAME.vtu (VTK XML) through meshio, and certifies the .vtk file against
the surface.  A hexcomb failure exits with the CLI's exit code.
"""
import os
import sys

import meshio

import hexcomb


def main(surface_path, out_dir):
    surface = hexcomb.read_surface(surface_path)
    info = surface.info()
    print(f"{surface.name}: {info['quads']} quads, hexable: {'yes' if info['hexable'] else 'no (' + info['reason'] + ')'}")

    def progress(nodes, hex_budget, seconds):
        print(f"  search: {nodes} nodes, {hex_budget} hexes, {seconds:.1f} s", file=sys.stderr)

    result = surface.mesh(progress=progress)
    print(f"{result.hex_count} hexes by {result.strategy} (source: {result.source}), certified")

    os.makedirs(out_dir, exist_ok=True)
    mesh = result.to_meshio()
    vtk = os.path.join(out_dir, surface.name + ".vtk")
    meshio.write(vtk, mesh, file_format="vtk42", binary=False)
    meshio.write(os.path.join(out_dir, surface.name + ".vtu"), mesh)

    check = hexcomb.check(vtk, boundary=surface)
    print(f"{os.path.basename(vtk)}: valid: {'yes' if check['valid'] else 'no'}")
    return 0 if check["valid"] else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    try:
        sys.exit(main(sys.argv[1], sys.argv[2]))
    except hexcomb.Error as e:
        print(f"hexcomb: {e}", file=sys.stderr)
        sys.exit(e.exit_code)
