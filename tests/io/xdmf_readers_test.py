"""The trajectory's XDMF sidecar opened by the readers people use, each given a
relative path: meshio's TimeSeriesReader (Debian python3-meshio) and, where
ParaView is installed, its three XDMF readers under headless pvpython. Each
must see every frame, every mass and spring, and the last frame's coordinates
exactly as h5py reads them from /positions.

usage: xdmf_readers_test.py meshio|paraview SPRINGBOK SCENE WORKDIR
Exits 77 (skipped) when the reader is not installed.
"""
import json
import os
import shutil
import subprocess
import sys

SKIP = 77

# Run by pvpython: what one ParaView reader sees, as JSON.
PARAVIEW_PROBE = r"""
import json, sys
from paraview import simple, servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
path, reader = sys.argv[1], sys.argv[2]
source = (simple.XDMFReader(FileNames=[path]) if reader == "XDMFReader"
          else getattr(simple, reader)(FileName=path))
source.UpdatePipelineInformation()
times = list(source.TimestepValues)
source.UpdatePipeline(times[-1])
data = servermanager.Fetch(source)
if data.IsA("vtkMultiBlockDataSet"):
    blocks = data.NewIterator()
    blocks.InitTraversal()
    data = blocks.GetCurrentDataObject()
points = data.GetPoints()
print(json.dumps({
    "steps": len(times),
    "points": data.GetNumberOfPoints(),
    "cells": data.GetNumberOfCells(),
    "last": vtk_to_numpy(points.GetData()).tolist() if points else [],
    "arrays": sorted([data.GetPointData().GetArrayName(i)
                      for i in range(data.GetPointData().GetNumberOfArrays())] +
                     [data.GetCellData().GetArrayName(i)
                      for i in range(data.GetCellData().GetNumberOfArrays())]),
}))
"""


def expected(h5_path):
    import h5py
    with h5py.File(h5_path, "r") as f:
        positions = f["positions"][()]
        return {"steps": positions.shape[0], "points": positions.shape[1],
                "cells": f["springs"].shape[0], "last": positions[-1].tolist(),
                "first": positions[0].tolist(), "tension": f["tension"][-1].tolist()}


def read_with_meshio(xdmf):
    try:
        import meshio
    except ImportError:
        print("meshio is not installed (Debian python3-meshio): skipped")
        sys.exit(SKIP)
    with meshio.xdmf.TimeSeriesReader(xdmf) as reader:
        points, cells = reader.read_points_cells()
        # meshio takes the mesh from the first frame, the rest as attributes
        _, point_data, cell_data = reader.read_data(reader.num_steps - 1)
        return {"steps": reader.num_steps, "points": len(points),
                "cells": sum(len(block.data) for block in cells),
                "cell_types": sorted({block.type for block in cells}),
                "first": points.tolist(), "last": point_data["position"].tolist(),
                "tension": cell_data["tension"][0].tolist(),
                "arrays": sorted(list(point_data) + list(cell_data))}


def read_with_paraview(xdmf, reader, cwd):
    probe = subprocess.run(["pvpython", "-c", PARAVIEW_PROBE, xdmf, reader], cwd=cwd,
                           capture_output=True, text=True, timeout=120)
    if probe.returncode != 0:
        sys.exit(f"{reader} on {xdmf} failed ({probe.returncode}):\n{probe.stderr[-3000:]}")
    return json.loads(probe.stdout.strip().splitlines()[-1])


def compare(what, seen, want, keys):
    bad = [k for k in keys if seen[k] != want[k]]
    for k in bad:
        print(f"{what}: {k} differs: saw {str(seen[k])[:200]}, h5py reads {str(want[k])[:200]}")
    if not bad:
        print(f"{what}: {seen['steps']} steps, {seen['points']} points, {seen['cells']} cells, "
              f"last frame equal to h5py's")
    return not bad


def main():
    reader, springbok, scene, work = sys.argv[1:5]
    springbok, scene, work = (os.path.abspath(p) for p in (springbok, scene, work))
    if reader == "paraview" and not shutil.which("pvpython"):
        print("pvpython is not installed (Debian paraview, python3-paraview): skipped")
        sys.exit(SKIP)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "out"))
    subprocess.run([springbok, "simulate", scene, "--duration", "0.5", "--every", "250",
                    "--out", "out/walk.h5"], cwd=work, check=True, stdout=subprocess.DEVNULL)
    want = expected(os.path.join(work, "out", "walk.h5"))
    keys = ["steps", "points", "cells", "last"]
    ok = True
    if reader == "meshio":
        for cwd, path in ((work, "out/walk.xdmf"), (os.path.join(work, "out"), "walk.xdmf")):
            os.chdir(cwd)
            seen = read_with_meshio(path)
            ok &= compare(f"meshio {path}", seen, want, keys + ["first", "tension"])
            if seen["cell_types"] != ["line"] or "velocity" not in seen["arrays"]:
                print(f"meshio {path}: cells {seen['cell_types']} (want line), arrays {seen['arrays']}")
                ok = False
    else:
        # ParaView's Xdmf3 readers join a bare file name to itself ("walk.xdmfwalk.h5"):
        # they are given the name with its folder, as relative paths
        cases = [("XDMFReader", "walk.xdmf", "out"), ("XDMFReader", "out/walk.xdmf", "."),
                 ("Xdmf3ReaderS", "./walk.xdmf", "out"), ("Xdmf3ReaderS", "out/walk.xdmf", "."),
                 ("Xdmf3ReaderT", "out/walk.xdmf", ".")]
        for name, path, folder in cases:
            seen = read_with_paraview(path, name, os.path.join(work, folder))
            ok &= compare(f"{name} {path}", seen, want, keys)
            for array in ("position", "velocity", "tension", "mass", "cable"):
                if array not in seen["arrays"]:
                    print(f"{name} {path}: no {array} array (has {seen['arrays']})")
                    ok = False
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
