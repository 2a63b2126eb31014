#!/usr/bin/env python3
"""The Markdown table of docs/benchmarks.md from bench/ab_planner_bench.sh's output: per row the
base (B) and new (N) build's minimum and median CPU time, evaluations and jerk."""
import re,sys
rows={}
for line in open(sys.argv[1]):
    m=re.match(r'([BN]) (\S+) cpu\[(\w+)\]: ([\d. e+-]+)\| (.*)',line)
    if not m: continue
    who,row,unit,vals,extra=m.groups()
    v=[float(x) for x in vals.split()]
    rows.setdefault(row,{})[who]=(v[0],v[len(v)//2],unit,extra.strip(',').split(','))
names={'0':'fixed','1':'weighted'}
def fmt(x,unit):
    if unit=='ms' and x>=1000: return '%.2f s'%(x/1000)
    if x<1: return '%.3f ms'%x
    return '%.0f ms'%x if x>=100 else '%.1f ms'%x
print('| via points | policy | before: CPU, min / median | now: CPU, min / median | evaluations, before / now | jerk [mm^2/s^5], before / now |')
print('| ---: | --- | ---: | ---: | ---: | ---: |')
for row,d in rows.items():
    b=d['B'];n=d['N']
    m=re.match(r'plan/via:(\d+)/policy:(\d)/knots:(\d)/timed:(\d)',row)
    if m:
        via,pol,kn,tm=m.groups()
        p=names[pol]+(', optimised knots' if kn=='1' else '')+(', pins and holds' if tm=='1' else '')
        # extra: baseline_jerk, evaluations, jerk, total_time_s, windowed
        print('| %s | %s | %s / %s | %s / %s | %s / %s | %s / %s |'%(via,p,fmt(b[0],b[2]),fmt(b[1],b[2]),fmt(n[0],n[2]),fmt(n[1],n[2]),b[3][1],n[3][1],b[3][2],n[3][2]))
    else:
        via=row.split(':')[1]
        print('| %s | shortest feasible time | %s / %s | %s / %s | %s / %s | T found: see below |'%(via,fmt(b[0],b[2]),fmt(b[1],b[2]),fmt(n[0],n[2]),fmt(n[1],n[2]),b[3][0],n[3][0]))
