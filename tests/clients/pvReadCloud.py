"""ParaView (pvpython, no display) opens a written sphFoam case with its
built-in OpenFOAM reader and the solver's .pvd series, and sees every
particle with its fields at the latest time.

    pvpython pvReadCloud.py CASE"""
import os
import re
import sys
from paraview.simple import OpenFOAMReader, PVDReader
from paraview import servermanager

case = sys.argv[1]
log = open(os.path.join(case, 'log.sphFoam')).read()
expected = int(re.search(r'sphCloud: (\d+) particles \(', log).group(1))
fields = ['U', 'rho', 'p', 'kind', 'origId']
ok = True

foam = os.path.join(case, 'case.foam')
open(foam, 'a').close()
r = OpenFOAMReader(FileName=foam)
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
block = data.GetBlock(0)
while block is not None and block.IsA('vtkMultiBlockDataSet'):
    block = block.GetBlock(0)
n = block.GetNumberOfPoints()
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
nTimes = len([t for t in os.listdir(case)
              if re.match(r'^[0-9.e+-]+$', t) and os.path.isdir(os.path.join(case, t, 'lagrangian'))])
print('time directories with a cloud:', nTimes)
ok &= len(pvdTimes) == nTimes and all(f in arrays for f in fields)

print('expected', expected, 'particles:', 'OK' if ok else 'FAIL')
sys.exit(0 if ok else 1)
