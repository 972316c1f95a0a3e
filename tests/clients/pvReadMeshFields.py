"""foamToVTK converts sphToMesh's volume fields and ParaView reads them:
alpha.sph, U.sph and p.sph on every cell of the latest time, alpha.sph in
[0, 1], water (alpha.sph > 0.5) in the cell at the bottom left corner,
none in the top right one.

    pvpython pvReadMeshFields.py CASE    (after foamToVTK -latestTime in CASE)"""
import glob
import os
import sys
from paraview.simple import XMLUnstructuredGridReader
from paraview import servermanager
from vtk.util.numpy_support import vtk_to_numpy

case = sys.argv[1]
files = sorted(glob.glob(os.path.join(case, 'VTK', '*', 'internal.vtu'))
               + glob.glob(os.path.join(case, 'VTK', '*_[0-9]*.vtu')))
if not files:
    print('FAIL: foamToVTK wrote no internal mesh file'); sys.exit(1)
r = XMLUnstructuredGridReader(FileName=files[-1])
r.CellArrayStatus = r.CellArrayStatus.Available
r.UpdatePipeline()
d = servermanager.Fetch(r)
cd = d.GetCellData()
arrays = [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())]
n = d.GetNumberOfCells()
print(files[-1], 'cells', n, 'arrays', arrays)
ok = all(f in arrays for f in ('alpha.sph', 'U.sph', 'p.sph'))
if ok:
    alpha = vtk_to_numpy(cd.GetArray('alpha.sph'))
    ok &= len(alpha) == n and alpha.min() >= 0 and alpha.max() <= 1
    ok &= cd.GetArray('U.sph').GetNumberOfComponents() == 3
    # blockMesh numbers cells x fastest from the bottom left corner
    print('alpha.sph range', alpha.min(), alpha.max(), 'first cell', alpha[0], 'last', alpha[-1])
    ok &= alpha[0] > 0.5 and alpha[-1] == 0
print('OK' if ok else 'FAIL')
sys.exit(0 if ok else 1)
