import sys,csv,math
d=sys.argv[1]
sx,sy,sa=[float(v) for v in sys.argv[2].split(',')] if len(sys.argv)>2 else (2.7,0.7,25)
sa=math.radians(sa)
rows=list(csv.DictReader(open(d+'/log.csv')))
def judge(r):
    bx,by,b=float(r['box_x_m']),float(r['box_y_m']),float(r['box_yaw_rad'])
    c,s=math.cos(sa),math.sin(sa)
    cs=[]
    for ex,ey in ((0.2,0.15),(0.2,-0.15),(-0.2,0.15),(-0.2,-0.15)):
        wx=bx+math.cos(b)*ex-math.sin(b)*ey; wy=by+math.sin(b)*ex+math.cos(b)*ey
        dx,dy=wx-sx,wy-sy
        cs.append((c*dx+s*dy,-s*dx+c*dy))
    inside=all(-0.22<=a<=0.20+1e-3 and abs(l)<=0.19+1e-3 for a,l in cs)
    front=max(a for a,l in cs)
    dx,dy=bx-sx,by-sy
    return inside and front>=0.17, c*dx+s*dy, -s*dx+c*dy, math.degrees(b)-math.degrees(sa), front
first=None
for r in rows:
    ok,al,la,ye,fr=judge(r)
    if ok and first is None: first=float(r['t'])
    if not ok: first=None
r=rows[-1]; ok,al,la,ye,fr=judge(r)
print(f"final t={float(r['t']):.1f} seated={ok} along={al:+.3f} lat={la:+.3f} yaw_err={ye:+.1f}deg front={fr:+.3f} seated_since={first}")
