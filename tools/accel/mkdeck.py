#!/usr/bin/env python3
# mkdeck.py OUT.deck V NCYCLES WTOL [ACCEL [DEPTH [TOL [BETA]]]] [CARD|f1|f2...]...
# The Fig. 6a scene (mu_T = 1, F_hat = -0.0047, stroke 60 eps, E0/Einf 0.1,
# nu 0.49, R 100 eps) at V_hat = V, as a fixed-format deck.
import sys
def card(key, *f):
    return key.ljust(10) + ''.join(str(x).rjust(10) for x in f)
a = sys.argv[1:]
out, v, ncyc, wtol = a[0], a[1], a[2], a[3]
lines = [card('TITLE') + 'fig6a scene V_hat ' + v, card('MATERIAL', 0.1, 0.49), card('INDENTER', 100.0),
         card('ADHESION', 1.0), card('LOAD', -0.0047), card('SLIDING', v, 60.0, ncyc, 0, wtol)]
rest = a[4:]
cyc = []
while rest and '|' not in rest[0]:
    cyc.append(rest.pop(0))
if cyc:
    lines.append(card('CYCLE', *cyc))
for r in rest:
    p = r.split('|')
    lines.append(card(p[0], *p[1:]))
lines.append('END')
open(out, 'w').write('\n'.join(lines) + '\n')
