import sys,csv,math
d=sys.argv[1]; step=int(sys.argv[2]) if len(sys.argv)>2 else 400
sx,sy,sa=[float(v) for v in sys.argv[3].split(',')] if len(sys.argv)>3 else (2.7,0.7,25)
sa=math.radians(sa)
r0=open(d+'/log.csv').readline().strip().split(',')
ix={n:i for i,n in enumerate(r0)}
rows=list(csv.reader(open(d+'/log.csv')))[1:]
for r in rows[::step]:
    g=lambda n: float(r[ix[n]])
    t=g('t'); bx,by,bya=g('box_x_m'),g('box_y_m'),g('box_yaw_rad')
    dx,dy=bx-sx,by-sy
    al=math.cos(sa)*dx+math.sin(sa)*dy; la=-math.sin(sa)*dx+math.cos(sa)*dy
    print(f"{t:5.1f} along={al:+.2f} lat={la:+.2f} boxyaw={math.degrees(bya):+5.0f} robot=({g('robot_x_m'):+.2f},{g('robot_y_m'):+.2f},{math.degrees(g('robot_yaw_rad')):+4.0f}) u={int(g('u_s'))}{int(g('u_y'))}{int(g('u_a'))} th={g('theta_h_rad'):+.3f} ph={g('phi_h_rad'):+.2f} cL{int(g('contact_l'))}R{int(g('contact_r'))}")
