"""Particles coloured by speed with velocity vectors at the paper's times
(Figs. 7 and 8), from the solver's VTK/sphCloud.pvd series.

    xvfb-run -a pvbatch pictures.py [t1 t2 ...]

Writes waveImpactSlope_<t>.png (fluid coloured by |U|, vectors on every
particle, wall particles grey) for each time, the nearest written time."""
import os
import sys
from paraview.simple import *

times = [float(t) for t in sys.argv[1:]] or [2.12, 2.23, 2.38, 2.71, 2.81]
reader = PVDReader(FileName=os.path.join('VTK', 'sphCloud.pvd'))
reader.UpdatePipelineInformation()
available = list(reader.TimestepValues)

view = CreateView('RenderView')
view.ViewSize = [1000, 1000]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

fluid = Threshold(Input=reader, Scalars=['POINTS', 'kind'])
walls = Threshold(Input=reader, Scalars=['POINTS', 'kind'])
try:
    fluid.LowerThreshold, fluid.UpperThreshold = -0.5, 0.5
    walls.LowerThreshold, walls.UpperThreshold = 0.5, 2.5
except AttributeError:
    fluid.ThresholdRange = [-0.5, 0.5]
    walls.ThresholdRange = [0.5, 2.5]

fd = Show(fluid, view)
fd.SetRepresentationType('Points')
fd.PointSize = 3
ColorBy(fd, ('POINTS', 'U', 'Magnitude'))
lut = GetColorTransferFunction('U')
lut.ApplyPreset('Jet', True)
lut.RescaleTransferFunction(0.0, 2.5)
bar = GetScalarBar(lut, view)
bar.Title = '|U| (m/s)'
bar.ComponentTitle = ''
bar.TitleColor = bar.LabelColor = [0, 0, 0]
fd.SetScalarBarVisibility(view, True)

wd = Show(walls, view)
wd.SetRepresentationType('Points')
wd.PointSize = 3
wd.ColorArrayName = [None, "None"]
wd.AmbientColor = wd.DiffuseColor = [0.5, 0.5, 0.5]

# Vectors on a subset of the fluid particles, length 0.02 m per m/s
mask = MaskPoints(Input=fluid, OnRatio=8, GenerateVertices=0,
                  MaximumNumberofPoints=100000)
glyph = Glyph(Input=mask, GlyphType='Arrow')
glyph.OrientationArray = ['POINTS', 'U']
glyph.ScaleArray = ['POINTS', 'U']
glyph.ScaleFactor = 0.02
gd = Show(glyph, view)
gd.ColorArrayName = [None, "None"]
gd.AmbientColor = gd.DiffuseColor = [0, 0, 0]

text = Text()
td = Show(text, view)
td.Color = [0, 0, 0]
td.FontSize = 14
td.WindowLocation = 'Upper Left Corner'

view.CameraPosition = [0.33, 0.42, 3]
view.CameraFocalPoint = [0.33, 0.42, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.48

for t in times:
    tw = min(available, key=lambda a: abs(a - t))
    text.Text = 't = %.2f s' % tw
    view.ViewTime = tw
    Render(view)
    name = 'waveImpactSlope_%.2f.png' % t
    SaveScreenshot(name, view, ImageResolution=[1000, 1000])
    print('wrote', name, 'at t =', tw)
