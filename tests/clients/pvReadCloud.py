"""ParaView (pvpython, no display) opens a written sphFoam case with its
built-in OpenFOAM reader and the solver's .pvd series, and sees every
particle with its fields at the latest time. With --decomposed, a parallel
run's case: the reader's Decomposed Case (processor clouds) and the .pvd of
.pvtp pieces.

    pvpython pvReadCloud.py CASE [--decomposed]"""
import os
import re
import sys
from paraview.simple import OpenFOAMReader, PVDReader
from paraview import servermanager
from sphfoam.foamcase import logged_particle_count

case = sys.argv[1]
decomposed = '--decomposed' in sys.argv[2:]
expected = logged_particle_count(case)
fields = ['U', 'rho', 'p', 'kind', 'origId']
ok = True

foam = os.path.join(case, 'case.foam')
open(foam, 'a').close()
r = OpenFOAMReader(FileName=foam)
if decomposed:
    r.CaseType = 'Decomposed Case'
r.UpdatePipelineInformation()
regions = list(r.GetProperty('MeshRegions').Available)
print('regions', regions)
if 'lagrangian/sphCloud' not in regions:
    print('FAIL: no lagrangian/sphCloud region'); sys.exit(1)
r.MeshRegions = ['lagrangian/sphCloud']
r.LagrangianArrays = r.LagrangianArrays.Available
times = list(r.TimestepValues)
r.UpdatePipeline(times[-1])
data = servermanager.Fetch(r)


def leaves(b):
    # The particle sets of the (possibly nested) multiblock
    if b is None:
        return []
    if b.IsA('vtkMultiBlockDataSet'):
        return [l for i in range(b.GetNumberOfBlocks()) for l in leaves(b.GetBlock(i))]
    return [b]


blocks = leaves(data)
n = sum(b.GetNumberOfPoints() for b in blocks)
block = blocks[0]
arrays = [block.GetPointData().GetArrayName(i) for i in range(block.GetPointData().GetNumberOfArrays())]
print('OpenFOAM reader: time', times[-1], 'points', n, 'arrays', arrays)
ok &= n == expected and all(f in arrays for f in fields)

pvd = PVDReader(FileName=os.path.join(case, 'VTK', 'sphCloud.pvd'))
pvd.UpdatePipelineInformation()
pvdTimes = list(pvd.TimestepValues)
pvd.UpdatePipeline(pvdTimes[-1])
d = servermanager.Fetch(pvd)
arrays = [d.GetPointData().GetArrayName(i) for i in range(d.GetPointData().GetNumberOfArrays())]
print('pvd: %d times, last %g, points %d, verts %d, arrays %s'
      % (len(pvdTimes), pvdTimes[-1], d.GetNumberOfPoints(), d.GetNumberOfCells(), arrays))
ok &= d.GetNumberOfPoints() == expected and d.GetNumberOfCells() == expected
where = os.path.join(case, 'processor0') if decomposed else case
nTimes = len([t for t in os.listdir(where)
              if re.match(r'^[0-9.e+-]+$', t) and os.path.isdir(os.path.join(where, t, 'lagrangian'))])
print('time directories with a cloud:', nTimes)
ok &= len(pvdTimes) == nTimes and all(f in arrays for f in fields)

print('expected', expected, 'particles:', 'OK' if ok else 'FAIL')
sys.exit(0 if ok else 1)
