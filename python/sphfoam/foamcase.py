"""Readers of what an OpenFOAM case holds after an sphFoam (or interFoam)
run: time directories, ascii fields and clouds, the solver's .vtp/.pvd
series and the function objects' postProcessing/ output."""

import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

from . import csvio, series

_NUMBER = r'[-\d.eE+]+'
_POINT = re.compile(r'\(\s*(%s)\s+(%s)\s+(%s)\s*\)' % ((_NUMBER,)*3))
_VECTOR = re.compile(r'\(([^ ()]+) ([^ ()]+) ([^ ()]+)\)')


# Time directories ------------------------------------------------------------

def time_dirs(path):
    """Entries under path whose name is a number (time directories, a
    function object's start times), in time order"""
    out = []
    for d in glob.glob(os.path.join(path, '*')):
        try:
            out.append((float(os.path.basename(d)), d))
        except ValueError:
            pass
    return [d for _, d in sorted(out)]


def latest_time(case):
    """Name of the case's latest time directory; None if it has none"""
    names = [d for d in os.listdir(case)
             if re.fullmatch(r'[-+0-9.eE]+', d) and os.path.isdir(os.path.join(case, d))]
    return max(names, key=float) if names else None


def time_dir_at(case, t):
    """Name of the time directory of case at t (within 1e-6); None if none"""
    best = None
    for d in os.listdir(case):
        try:
            v = float(d)
        except ValueError:
            continue
        if abs(v - t) < 1e-6:
            best = d
    return best


def point_of(line):
    """The first (x y z) of a line (a probe's position in a header) as a
    tuple of floats; None if the line has none"""
    m = _POINT.search(line)
    return tuple(float(v) for v in m.groups()) if m else None


def logged_particle_count(case):
    """Particles the cloud reported at its start (log.sphFoam)"""
    with open(os.path.join(case, 'log.sphFoam')) as f:
        log = f.read()
    return int(re.search(r'sphCloud: (\d+) particles \(', log).group(1))


# Ascii fields and clouds -----------------------------------------------------

def read_internal(path):
    """internalField of an ASCII OpenFOAM scalar field as a list (or a
    single value when uniform)."""
    with open(path) as f:
        text = f.read()
    i = text.index('internalField')
    m = re.match(r'internalField\s+uniform\s+([^;]+);', text[i:])
    if m:
        return float(m.group(1))
    m = re.match(r'internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(', text[i:])
    if not m:
        raise ValueError('cannot parse internalField of ' + path)
    n = int(m.group(1))
    start = i + m.end()
    vals = text[start:text.index(')', start)].split()
    if len(vals) != n:
        raise ValueError('%s: %d values, expected %d' % (path, len(vals), n))
    return [float(v) for v in vals]


def cell_centres(case):
    """(x, y) of the cell centres, from 0/Cx and 0/Cy: written by
    'postProcess -func writeCellCentres -time 0' when missing"""
    if not os.path.exists(os.path.join(case, '0', 'Cx')):
        import subprocess
        subprocess.run(['postProcess', '-case', case, '-func', 'writeCellCentres',
                        '-time', '0'], check=True, stdout=subprocess.DEVNULL)
    return (read_internal(os.path.join(case, '0', 'Cx')),
            read_internal(os.path.join(case, '0', 'Cy')))


def ascii_body(path):
    """An ascii OpenFOAM file after its FoamFile header, comments removed;
    exits naming the file when it is binary"""
    with open(path, 'rb') as f:
        raw = f.read()
    text = raw.decode('latin-1')
    if re.search(r'format\s+binary', text[:2000]):
        sys.exit(path + ': binary; write the clouds in ascii (writeFormat ascii, writePrecision 17)')
    text = text[text.index('}', text.index('FoamFile')) + 1:]
    return re.sub(r'//.*', '', text)


def cloud_values(time_dir, name, cloud='sphCloud'):
    """Values of one field of an ascii cloud, in particle order: tuples for
    positions and U, floats otherwise; a uniform list n{value} expanded"""
    t = ascii_body(os.path.join(time_dir, 'lagrangian', cloud, name))
    uniform = re.search(r'(\d+)\s*\{([^}]*)\}', t)
    if uniform and '(' not in t.split('{', 1)[0]:
        n, v = int(uniform.group(1)), uniform.group(2).strip()
        return [tuple(map(float, v.strip('()').split())) if '(' in v else float(v)] * n
    t = t.split('(', 1)[1].rsplit(')', 1)[0]
    if name in ('positions', 'U'):
        return [tuple(map(float, m)) for m in _VECTOR.findall(t)]
    return [float(v) for v in t.split()]


def cloud_positions(time_dir, cloud='sphCloud'):
    """{origId: position} of an ascii cloud"""
    ids = [int(v) for v in cloud_values(time_dir, 'origId', cloud)]
    return dict(zip(ids, cloud_values(time_dir, 'positions', cloud)))


def position_differences(pa, pb):
    """Per particle of two clouds {origId: position}, the largest component
    difference; None if the clouds hold other particles (or none)"""
    if set(pa) != set(pb) or not pa:
        return None
    return [max(abs(x - y) for x, y in zip(pa[k], pb[k])) for k in pa]


# The solver's VTK series -----------------------------------------------------

def read_pvd(pvd):
    """[(time, file)] of a .pvd collection"""
    root = ET.parse(pvd).getroot()
    base = os.path.dirname(pvd)
    return [(float(d.get("timestep")), os.path.join(base, d.get("file")))
            for d in root.iter("DataSet")]


def read_vtp(path):
    """Points and point arrays (numpy) of a .vtp written by sphFoam, read
    with ParaView's VTK (appended, compressed or inline data)"""
    try:
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
        from vtkmodules.util.numpy_support import vtk_to_numpy
    except ImportError:
        from paraview.vtk.vtkIOXML import vtkXMLPolyDataReader
        from paraview.vtk.util.numpy_support import vtk_to_numpy
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    x = vtk_to_numpy(pd.GetPoints().GetData())
    arrays = {pd.GetPointData().GetArrayName(i):
              vtk_to_numpy(pd.GetPointData().GetArray(i))
              for i in range(pd.GetPointData().GetNumberOfArrays())}
    return x, arrays


# Function objects' output (postProcessing/<name>/<start time>/) ---------------

def function_object_file(case, pattern):
    """First file under case/postProcessing whose name matches pattern"""
    for root, _, files in os.walk(os.path.join(case, 'postProcessing')):
        for f in files:
            if re.fullmatch(pattern, f):
                return os.path.join(root, f)
    return None


def function_object_columns(name, case='.'):
    """({column: [float]}, '#' lines of the first part) of
    postProcessing/<name>/<start>/*.csv, restarts joined: a later part
    replaces the rows from its first time on"""
    paths = sorted(glob.glob(os.path.join(case, 'postProcessing', name, '*', '*.csv')),
                   key=lambda p: float(p.split('/')[-2]))
    head, comments, rows = None, [], []
    for path in paths:
        first = True
        for line in open(path):
            if line.startswith('#'):
                if path == paths[0]:
                    comments.append(line)
            elif first:
                head, first = line.strip().split(','), False
            else:
                v = [float(x) for x in line.split(',')]
                while rows and rows[-1][0] >= v[0]:
                    rows.pop()
                rows.append(v)
    cols = {h: [r[i] for r in rows] for i, h in enumerate(head)}
    return cols, comments


def wall_pressure(case, name, column=r'p_\d+'):
    """wallPressureProbes `name`: (times, face means, probe heights y) of
    the columns matching `column` (p_0, ...: each probe's value, the
    sensor's face mean when it has a sensorDiameter; p_0_centre, ...: the
    centre values then), restarts joined; None when nothing matches"""
    parts, ys = [], None
    for d in time_dirs(os.path.join(case, 'postProcessing', name)):
        f = os.path.join(d, 'wallPressure.csv')
        if not os.path.isfile(f):
            continue
        at = {}
        with open(f) as fh:
            for line in fh:
                m = re.match(r'#\s*(p_\d+) at ', line)
                if m:
                    at[m.group(1)] = point_of(line)
        head, data = csvio.read_rows(f)
        cols = [i for i, h in enumerate(head) if re.fullmatch(column, h)]
        if not cols:
            return None
        ys = [at[re.match(r'p_\d+', head[i]).group(0)][1] for i in cols]
        parts.append([(float(r[0]), [float(r[i]) for i in cols]) for r in data])
    if not parts:
        return None
    rows = series.joined(parts)
    return [t for t, _ in rows], [series.face_mean(ys, r) for _, r in rows], ys


def interfoam_gauge_pressure(case, g, rhoAir, name='sensor'):
    """interFoam's `probes` of p: (times, face means of the gauge
    pressure, probe heights y), restarts joined; None when there are none"""
    parts, ys = [], None
    for d in time_dirs(os.path.join(case, 'postProcessing', name)):
        f = os.path.join(d, 'p')
        if not os.path.isfile(f):
            continue
        rows, ys = [], []
        with open(f) as fh:
            for line in fh:
                if line.startswith('# Probe') and '(' in line:
                    ys.append(point_of(line)[1])
                elif not line.startswith('#') and line.strip():
                    v = [float(x) for x in line.split()]
                    rows.append((v[0], v[1:]))
        parts.append(rows)
    if not parts:
        return None
    rows = series.joined(parts)
    # Gauge pressure: interFoam's p = p_rgh + rho g.x (hRef 0) reads
    # -rho_air g y in the still atmosphere (p_rgh = 0 at the open top)
    return ([t for t, _ in rows],
            [series.face_mean(ys, [p + rhoAir*g*y for p, y in zip(r, ys)]) for _, r in rows], ys)


def wave_gauges(case, name):
    """waveGauges `name`: (each gauge's base point, [(t, [elevation, ...])])
    with restarts joined; None when it wrote nothing"""
    parts, points = [], None
    for d in time_dirs(os.path.join(case, 'postProcessing', name)):
        f = os.path.join(d, 'waveGauges.csv')
        if not os.path.isfile(f):
            continue
        with open(f) as fh:
            points = [point_of(line) for line in fh if line.startswith('# eta_')]
        head, data = csvio.read_rows(f)
        parts.append([(float(r[0]), [float(v) for v in r[1:]]) for r in data])
    if not parts:
        return None
    return points, series.joined(parts)


def interfoam_line_integrals(case, name, set_name, field='alpha.water'):
    """interFoam's `sets` output postProcessing/<name>/<t>/<set>_<field>*:
    the integral of the field along the line at each time (h = integral of
    alpha dy), (times, integrals); ([], []) when there is none"""
    ts, hs = [], []
    for d in time_dirs(os.path.join(case, 'postProcessing', name)):
        fs = glob.glob(os.path.join(d, set_name + '_' + field + '*'))
        if not fs:
            continue
        pts = []
        with open(fs[0]) as fh:
            for line in fh:
                v = line.split()
                if len(v) >= 2 and not line.startswith('#'):
                    pts.append((float(v[0]), float(v[1])))
        pts.sort()
        h = series.integral(pts)
        t = float(os.path.basename(d))
        if not ts or t > ts[-1]:
            ts.append(t); hs.append(h)
    return ts, hs
