import sys,csv,math
rows=list(csv.DictReader(open(sys.argv[1]+'/log.csv')))
t0,t1=float(sys.argv[2]),float(sys.argv[3])
for r in rows[::125]:
    t=float(r['t'])
    if t<t0 or t>t1: continue
    g=lambda k: float(r[k])
    yaw=g('robot_yaw_rad'); c,s=math.cos(yaw),math.sin(yaw)
    mx=0.5*(g('hand_l_x_m')+g('hand_r_x_m')); my=0.5*(g('hand_l_y_m')+g('hand_r_y_m'))
    wx=g('robot_x_m')+c*mx-s*my; wy=g('robot_y_m')+s*mx+c*my
    by=g('box_yaw_rad'); bc,bs=math.cos(by),math.sin(by)
    fx=g('box_x_m')-0.2*bc; fy=g('box_y_m')-0.2*bs
    off=-bs*(wx-fx)+bc*(wy-fy)
    print(f"{t:5.2f} boxyaw={math.degrees(by):+5.1f} robyaw={math.degrees(yaw):+5.1f} rel={math.degrees(yaw-by):+5.1f} hand_mid_robot_y={my:+.3f} offset_on_face={off:+.3f} cL{r['contact_l']}R{r['contact_r']} Fl={g('force_l_x_n'):+.0f} Fr={g('force_r_x_n'):+.0f}")
