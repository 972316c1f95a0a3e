#!/usr/bin/python3
"""Piston motion (the paper's Fig. 6), wave gauges, slope pressures and wall
forces of a run, from constant/sphProperties and postProcessing/.

    plots.py      writes motion.png, gauges.png, forces.png and prints the
                  first stroke's wave against linear piston theory"""
import math
import re

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt

from sphfoam.foamcase import function_object_columns as csv  # restarts joined
from sphfoam.series import harmonic_fit
from sphfoam.waves import biesel_ratio, piston_height, wavenumber


def entry(text, key):
    return float(re.search(r'^%s\s+([^;]+);' % key, text, re.M).group(1))


props = open('constant/sphProperties').read()
S, T = entry(props, 'stroke'), entry(props, 'period')
end = entry(open('system/controlDict').read(), 'endTime')

# Motion: s = S/2 (1 - cos(2 pi t/T)), ds/dt = (pi S/T) sin(2 pi t/T)
ts = [end*i/1000 for i in range(1001)]
w = 2*math.pi/T
fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
a1.plot(ts, [0.5*S*(1 - math.cos(w*t)) for t in ts], 'k-')
a1.set_ylabel('displacement (m)')
a2.plot(ts, [0.5*S*w*math.sin(w*t) for t in ts], 'k-')
a2.set_ylabel('speed (m/s)')
a2.set_xlabel('t (s)')
a1.set_title('Piston: S = %g m, T = %g s' % (S, T))
for a in (a1, a2):
    a.grid(alpha=0.3)
fig.tight_layout()
fig.savefig('motion.png', dpi=80)

g, gc = csv('gauges')
fig, ax = plt.subplots(figsize=(8, 3.5))
for i, c in enumerate(k for k in g if k != 't'):
    x = re.search(r'at \(([^ ]+) ', gc[i + 1]).group(1)
    ax.plot(g['t'], g[c], label='x = %s m' % x)
ax.set_xlabel('t (s)')
ax.set_ylabel('elevation (m)')
ax.legend()
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig('gauges.png', dpi=80)

# The piston's wave against linear wave-maker theory (Biesel's H/S plus the
# evanescent modes at the gauge's distance from the piston's mean position
# S/2): first-harmonic least-squares fit over the first stroke's period,
# t = T/4 to 5T/4, before the slope's reflection is back. Only a guide here:
# the tank is shorter than half a wavelength and S = 0.12 m makes H/L near
# the breaking limit (doc/waveImpactSlope.md, "The piston's wave")
H0 = float(re.search(r'^H\s+([^;]+);', props, re.M).group(1))
kw = wavenumber(w, H0)
t0, t1 = 0.25*T, 1.25*T
print('piston wave: kh %.3f, H/L %.3f, Biesel H %.4f m; first harmonic over '
      '%.3f-%.3f s' % (kw*H0, biesel_ratio(kw*H0)*S*kw/(2*math.pi),
                       biesel_ratio(kw*H0)*S, t0, t1))
for i, c in enumerate(k for k in g if k != 't'):
    x = float(re.search(r'at \(([^ ]+) ', gc[i + 1]).group(1))
    sel = [j for j, t in enumerate(g['t']) if t0 <= t <= t1]
    fit = harmonic_fit([g['t'][j] for j in sel], [g[c][j] for j in sel], w)
    if fit:
        Hth = piston_height(x - 0.5*S, H0, w, S)
        print('  x = %.2f m: H1 %.4f m, linear theory %.4f m, ratio %.3f'
              % (x, 2*fit[0][0], Hth, 2*fit[0][0]/Hth))

f, _ = csv('forces')
p, pc = csv('slopePressure')
fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
a1.plot(f['t'], f['slope_Fx'], label='slope Fx')
a1.plot(f['t'], f['slope_Fy'], label='slope Fy')
a1.plot(f['t'], f['piston_Fx'], label='piston Fx')
a1.axhline(0.5*1000*9.81*0.4**2, color='k', ls=':', label='rho g H^2/2')
a1.set_ylabel('force (N/m)')
a1.legend(fontsize=8)
for i, c in enumerate(k for k in p if k != 't'):
    y = re.search(r'at \([^ ]+ ([^ ]+) ', pc[i + 1]).group(1)
    a2.plot(p['t'], p[c], label='slope, y = %s m' % y, lw=0.8)
a2.set_ylabel('pressure (Pa)')
a2.set_xlabel('t (s)')
a2.legend(fontsize=8)
for a in (a1, a2):
    a.grid(alpha=0.3)
fig.tight_layout()
fig.savefig('forces.png', dpi=80)
print('wrote motion.png gauges.png forces.png')
