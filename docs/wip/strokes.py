import sys,csv,math
rows=list(csv.DictReader(open(sys.argv[1]+'/log.csv')))
sx,sy,sa=[float(v) for v in sys.argv[2].split(',')] if len(sys.argv)>2 else (2.7,0.7,25)
sa=math.radians(sa)
def slot(r):
    dx,dy=float(r['box_x_m'])-sx,float(r['box_y_m'])-sy
    return math.cos(sa)*dx+math.sin(sa)*dy, -math.sin(sa)*dx+math.cos(sa)*dy
seg=None
for i,r in enumerate(rows):
    push=r['u_s']=='1'
    if push and seg is None: seg=i
    if (not push or i==len(rows)-1) and seg is not None:
        a,b=rows[seg],r; seg=None
        g=lambda r,k: float(r[k])
        dx,dy=g(b,'box_x_m')-g(a,'box_x_m'),g(b,'box_y_m')-g(a,'box_y_m')
        d=math.hypot(dx,dy)
        if d<0.005: continue
        mv=math.degrees(math.atan2(dy,dx))
        al,la=slot(b)
        print(f"{g(a,'t'):6.1f}-{g(b,'t'):6.1f} d={d:.3f} move={mv:+6.1f} yaw {math.degrees(g(a,'box_yaw_rad')):+5.1f}->{math.degrees(g(b,'box_yaw_rad')):+5.1f} rob {math.degrees(g(a,'robot_yaw_rad')):+5.1f}->{math.degrees(g(b,'robot_yaw_rad')):+5.1f} end along={al:+.2f} lat={la:+.2f}")
