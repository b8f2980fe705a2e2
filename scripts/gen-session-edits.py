#!/usr/bin/env python3
"""A session log of N one-key gain edits (hover, one edit per step), for the replay memory figure in the
README Benchmark section: python3 scripts/gen-session-edits.py 100000 > edits.toml"""
import sys
n = int(sys.argv[1])
print('format = "quadlab-session"\nversion = 2\ncontroller = "abftsmc"\nend_step = 100000\n')
print('[scenario]\nname = "hover"\nduration_s = 10.0\n\n[scenario.reference]\nkind = "hover"\nposition_m = [0.0, 0.0, 1.0]\n')
for i in range(n):
    s = min(i + 1, 100000)
    print(f"[[edit]]\nstep = {s}\nt_s = {s * 1e-4}\n[edit.gains.surface.phi]\nb1 = {5.0 + i % 7}")
