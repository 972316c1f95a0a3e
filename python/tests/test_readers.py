"""sphfoam.csvio, sphfoam.foamcase and sphfoam.experiments on small files
written here"""

import os

import pytest

from sphfoam import csvio, experiments, foamcase


def write(path, text):
    os.makedirs(os.path.dirname(str(path)), exist_ok=True)
    with open(path, 'w') as f:
        f.write(text)
    return str(path)


# csvio -----------------------------------------------------------------------

CSV = '# probe p_0 at (1 2 3)\nt,a,b\n0,1,2\n\n0.5,3,4.5\n'


def test_read_columns_skips_comments_and_blank_rows(tmp_path):
    p = write(tmp_path/'x.csv', CSV)
    assert csvio.read_columns(p) == {'t': [0.0, 0.5], 'a': [1.0, 3.0], 'b': [2.0, 4.5]}


def test_read_rows_and_dicts_keep_strings(tmp_path):
    p = write(tmp_path/'x.csv', CSV)
    assert csvio.read_rows(p) == (['t', 'a', 'b'], [['0', '1', '2'], ['0.5', '3', '4.5']])
    assert csvio.read_dicts(p)[1] == {'t': '0.5', 'a': '3', 'b': '4.5'}


def test_read_sampled_keeps_the_comment_lines(tmp_path):
    p = write(tmp_path/'x.csv', '# one\nt,a\n# two\n0,1\n1,2\n')
    assert csvio.read_sampled(p) == (['# one\n', '# two\n'], ['t', 'a'], [[0.0, 1.0], [1.0, 2.0]])


# Time directories, headers, logs ---------------------------------------------------

def test_time_dirs_in_numeric_order(tmp_path):
    for d in ('10', '2', '0.5', '0', 'constant', 'system'):
        os.makedirs(tmp_path/d)
    names = [os.path.basename(d) for d in foamcase.time_dirs(str(tmp_path))]
    assert names == ['0', '0.5', '2', '10']
    assert foamcase.latest_time(str(tmp_path)) == '10'
    assert foamcase.time_dir_at(str(tmp_path), 0.5000001) == '0.5'
    assert foamcase.time_dir_at(str(tmp_path), 0.6) is None


def test_latest_time_ignores_files_and_empty_cases(tmp_path):
    write(tmp_path/'20', 'a file, not a time')
    assert foamcase.latest_time(str(tmp_path)) is None


def test_point_of():
    assert foamcase.point_of('# p_3 at (3.22 -1.5e-2 0) in cell 5') == (3.22, -0.015, 0.0)
    assert foamcase.point_of('# no point here') is None


def test_logged_particle_count(tmp_path):
    write(tmp_path/'log.sphFoam', 'Create time\nsphCloud: 1234 particles (1000 fluid)\n')
    assert foamcase.logged_particle_count(str(tmp_path)) == 1234


# Ascii fields and clouds --------------------------------------------------------------

HEADER = 'FoamFile\n{\n    format      ascii;\n    class       %s;\n}\n// comment\n'


def test_read_internal(tmp_path):
    u = write(tmp_path/'u', HEADER % 'volScalarField' + 'internalField   uniform 0.5;\n')
    n = write(tmp_path/'n', HEADER % 'volScalarField'
              + 'internalField   nonuniform List<scalar> 3\n(\n1\n0.5\n0\n)\n;\n')
    bad = write(tmp_path/'b', HEADER % 'volScalarField'
                + 'internalField   nonuniform List<scalar> 4\n(\n1\n0.5\n0\n)\n;\n')
    assert foamcase.read_internal(u) == 0.5
    assert foamcase.read_internal(n) == [1.0, 0.5, 0.0]
    with pytest.raises(ValueError, match='3 values, expected 4'):
        foamcase.read_internal(bad)


def cloud(tmp_path, time, ids, positions, rho='3{1000}'):
    d = tmp_path/time/'lagrangian'/'sphCloud'
    write(d/'origId', HEADER % 'labelField' + '%d\n(\n%s\n)\n' % (len(ids), '\n'.join(map(str, ids))))
    write(d/'positions', HEADER % 'Cloud<sphParticle>' + '%d\n(\n%s\n)\n'
          % (len(positions), '\n'.join('(%r %r %r) 0' % p for p in positions)))
    write(d/'rho', HEADER % 'scalarField' + rho + '\n')
    return str(tmp_path/time)


def test_cloud_values_and_positions(tmp_path):
    a = cloud(tmp_path, '0', [2, 0, 1], [(0.0, 0.1, 0.0), (1.0, 1.1, 0.0), (2.0, 2.1, 0.5)])
    assert foamcase.cloud_values(a, 'rho') == [1000.0]*3          # uniform list
    assert foamcase.cloud_values(a, 'origId') == [2.0, 0.0, 1.0]
    assert foamcase.cloud_positions(a) == {2: (0.0, 0.1, 0.0), 0: (1.0, 1.1, 0.0),
                                           1: (2.0, 2.1, 0.5)}


def test_position_differences_match_by_id(tmp_path):
    a = {1: (0.0, 0.0, 0.0), 2: (1.0, 1.0, 1.0)}
    b = {2: (1.0, 1.25, 1.0), 1: (0.5, 0.0, 0.0)}
    assert sorted(foamcase.position_differences(a, b)) == [0.25, 0.5]
    assert foamcase.position_differences(a, {1: (0.0, 0.0, 0.0)}) is None
    assert foamcase.position_differences({}, {}) is None


def test_a_binary_cloud_is_refused_by_name(tmp_path):
    write(tmp_path/'0'/'lagrangian'/'sphCloud'/'U',
              'FoamFile\n{\n    format      binary;\n}\n3\n(\x00\x01)\n')
    with pytest.raises(SystemExit, match='binary'):
        foamcase.cloud_values(str(tmp_path/'0'), 'U')


# Function objects' output ---------------------------------------------------------------

def test_wall_pressure_joins_restarts_and_takes_the_face_mean(tmp_path):
    head = '# p_0 at (3 0.1 0)\n# p_1 at (3 0.3 0)\nt,p_0,p_0_centre,p_1,p_1_centre\n'
    write(tmp_path/'postProcessing'/'sensor'/'0'/'wallPressure.csv',
          head + '0,1,9,3,9\n0.1,2,9,4,9\n0.2,3,9,5,9\n')
    write(tmp_path/'postProcessing'/'sensor'/'0.1'/'wallPressure.csv',
          head + '0.1,7,9,7,9\n0.2,6,8,8,8\n0.3,5,7,7,7\n')
    ts, ps, ys = foamcase.wall_pressure(str(tmp_path), 'sensor')
    assert ts == [0.0, 0.1, 0.2, 0.3]
    assert ps == [2.0, 3.0, 4.0, 6.0]
    assert ys == [0.1, 0.3]
    ts, ps, ys = foamcase.wall_pressure(str(tmp_path), 'sensor', r'p_\d+_centre')
    assert ps == [9.0, 9.0, 9.0, 7.0]
    assert foamcase.wall_pressure(str(tmp_path), 'sensor', r'q_\d+') is None
    assert foamcase.wall_pressure(str(tmp_path), 'none') is None


def test_interfoam_gauge_pressure_adds_the_air_column(tmp_path):
    write(tmp_path/'postProcessing'/'sensor'/'0'/'p',
          '# Probe 0 (3 0.0 0)\n# Probe 1 (3 1.0 0)\n#  Time p\n0 0 -10\n1 5 -5\n')
    ts, ps, ys = foamcase.interfoam_gauge_pressure(str(tmp_path), 10.0, 1.0)
    assert ts == [0.0, 1.0] and ys == [0.0, 1.0]
    assert ps == [0.0, 5.0]             # (p0 + p1 + rho_air g y1)/2


def test_wave_gauges_and_line_integrals(tmp_path):
    write(tmp_path/'postProcessing'/'heights'/'0'/'waveGauges.csv',
          '# eta_0 at (2.7 0.01 0)\n# eta_1 at (2.2 0 0)\nt,eta_0,eta_1\n0,0.01,0.2\n1,0.3,0.1\n')
    points, rows = foamcase.wave_gauges(str(tmp_path), 'heights')
    assert points == [(2.7, 0.01, 0.0), (2.2, 0.0, 0.0)]
    assert rows == [(0.0, [0.01, 0.2]), (1.0, [0.3, 0.1])]
    for t, h in (('0', 0.5), ('0.5', 0.25)):
        write(tmp_path/'postProcessing'/'heights'/t/'H1_alpha.water.xy',
              '\n'.join('%g %g' % (0.1*j, 1.0 if 0.1*j < h - 1e-9 else 0.0) for j in range(11)))
    ts, hs = foamcase.interfoam_line_integrals(str(tmp_path), 'heights', 'H1')
    assert ts == [0.0, 0.5]
    assert hs == pytest.approx([0.45, 0.25])
    assert foamcase.interfoam_line_integrals(str(tmp_path), 'heights', 'H2') == ([], [])


def test_function_object_columns_a_restart_replaces_the_overlap(tmp_path):
    write(tmp_path/'postProcessing'/'forces'/'0'/'forces.csv', '# first\nt,F\n0,1\n1,2\n2,3\n')
    write(tmp_path/'postProcessing'/'forces'/'1.5'/'forces.csv', '# second\nt,F\n1.5,7\n2.5,8\n')
    cols, comments = foamcase.function_object_columns('forces', str(tmp_path))
    assert cols == {'t': [0.0, 1.0, 1.5, 2.5], 'F': [1.0, 2.0, 7.0, 8.0]}
    assert comments == ['# first\n']
    assert foamcase.function_object_file(str(tmp_path), r'forces\.csv').endswith('forces.csv')
    assert foamcase.function_object_file(str(tmp_path), r'none\.csv') is None


def test_read_pvd(tmp_path):
    p = write(tmp_path/'VTK'/'sphCloud.pvd',
              '<VTKFile type="Collection"><Collection>'
              '<DataSet timestep="0" file="sphCloud/sphCloud_0.vtp"/>'
              '<DataSet timestep="0.5" file="sphCloud/sphCloud_0.5.vtp"/>'
              '</Collection></VTKFile>')
    assert foamcase.read_pvd(p) == [
        (0.0, os.path.join(str(tmp_path/'VTK'), 'sphCloud/sphCloud_0.vtp')),
        (0.5, os.path.join(str(tmp_path/'VTK'), 'sphCloud/sphCloud_0.5.vtp'))]


# The experiments in data/validation -------------------------------------------------------

def test_experiments_read_in_time_order():
    v = experiments.project_validation_dir()
    front, height = experiments.martin_moyce_front(v), experiments.martin_moyce_height(v)
    assert len(front['T']) == len(front['Z_over_a']) > 5
    assert len(height['T_derived']) == len(height['H_over_2a']) > 5
    assert front['Z_over_a'][0] == pytest.approx(1.0, abs=0.2)   # the front starts at a
    bT, bP = experiments.buchner_p1(v)
    zt, zP = experiments.zhou_pressure(v, 1000*9.81*0.6)
    zh = experiments.zhou_heights(v, 0.6)
    for ts in (bT, zt, [t for t, _ in zh['H1']], [t for t, _ in zh['H2']]):
        assert len(ts) > 10 and ts == sorted(ts)
    assert 0.3 < max(bP) < 3 and 0.3 < max(zP) < 3         # p/(rho g H) of an impact
    assert all(0 <= h < 1 for _, h in zh['H1'] + zh['H2'])


def test_validation_dir_from_the_environment(monkeypatch):
    monkeypatch.setenv('SPHFOAM_VALIDATION', '/elsewhere')
    assert experiments.validation_dir() == '/elsewhere'
    monkeypatch.delenv('SPHFOAM_VALIDATION')
    assert os.path.isfile(os.path.join(experiments.validation_dir(),
                                       experiments.MARTIN_MOYCE_FRONT))
