"""Sizing of the CALM buoy of calm-buoy-6dof (issue 16): its static heave and
tilt under a hawser pull, by hand (no moorsim code).

    python3 calm-buoy-16m-design.py [HAWSER_KN ...]

The buoy: a cylinder D = 16 m, draft 4.5 m (without the legs), G 1 m below
the waterline; six 76 mm studless chain legs of 375 m to anchors on a 350 m
radius in 82.5 m, their chain stoppers on the skirt (radius 11 m) at the keel;
the hawser on the turntable at the waterline, pulling towards -x (the tanker
downstream of the buoy in environment 1). Each leg is the elastic catenary
with seabed contact (no friction), in closed form. The buoy's heave
balances rho g A_wp dz = the legs' vertical pull (iterated with the offset
that makes the legs' horizontal pull equal the hawser's); its tilt is
rho g V GM theta = M_y, the moment of the legs' and the hawser's forces
about the centre of flotation (the buoy's axis at the waterline), with
M_y = sum z F_x - x F_z over the attachment points (body-fixed arms, the
buoy level). A positive M_y with the hawser towards -x means the buoy
pitches its hawser side up.
"""
import sys

import numpy as np
from scipy.optimize import brentq, fsolve

g=9.80665; rho=1025.0
d=0.076; w=0.87*19.9e3*d*d*g; EA=85.4e9*d*d; L=375.0; depth=82.5; Ra=350.0
def cat(xf,zf):
    # elastic catenary with seabed contact, no friction -> H,V at fairlead
    def grounded(H):
        V=np.sqrt(zf*zf*w*w+2*zf*w*H)
        for _ in range(5):  # elastic stretch in z (tiny)
            z_el=zf-V*V/(2*EA*w); V=np.sqrt(z_el*z_el*w*w+2*z_el*w*H)
        return V, L-V/w+H/w*np.arcsinh(V/H)+H*L/EA
    Hmax=1e8
    if grounded(Hmax)[0]<w*L or True:
        f=lambda lh: grounded(np.exp(lh))[1]-xf
        try:
            lh=brentq(f,np.log(1e-2),np.log(2e7))
            H=np.exp(lh); V,_=grounded(H)
            if V<w*L: return H,V
        except ValueError: pass
    def res(p):
        H,V=np.exp(p); Va=V-w*L
        x=H/w*(np.arcsinh(V/H)-np.arcsinh(Va/H))+H*L/EA
        z=H/w*(np.sqrt(1+(V/H)**2)-np.sqrt(1+(Va/H)**2))+(V*V-Va*Va)/(2*EA*w)
        return [x-xf,z-zf]
    s,info,ier,msg=fsolve(res,[np.log(1e6),np.log(1.2*w*L)],full_output=True)
    if ier==1: return np.exp(s)
    raise RuntimeError((xf,zf))
def legs(dx,Rs,zf_body,dz):
    """buoy centre moved by dx (x) and dz (heave); returns total force and per-leg (H,V,th)"""
    F=np.zeros(3); out=[]
    for k in range(6):
        th=np.radians(60*k)
        fl=np.array([Rs*np.cos(th)+dx,Rs*np.sin(th),zf_body+dz])
        an=np.array([Ra*np.cos(th),Ra*np.sin(th),-depth])
        dd=fl-an; xf=np.hypot(dd[0],dd[1]); e=dd[:2]/xf
        H,V=cat(xf,dd[2])
        f=np.array([-H*e[0],-H*e[1],-V]); F+=f; out.append((fl,f))
    return F,out

def design(D, T, zg, Rs, zf, zh, Th):
    R = D / 2
    Awp = np.pi * R * R
    vol = Awp * T

    def heave_res(dz, dx):
        F, _ = legs(dx, Rs, zf, dz)
        return rho * g * Awp * dz - F[2]

    dz0 = brentq(lambda z: heave_res(z, 0.0), -3, 0.5)
    F0, _ = legs(0, Rs, zf, dz0)
    dx = -5.0
    for _ in range(30):
        dz = brentq(lambda z: heave_res(z, dx), -5, 0.5)
        dx = brentq(lambda x: legs(x, Rs, zf, dz)[0][0] - Th, -40, 0)
    dz = brentq(lambda z: heave_res(z, dx), -5, 0.5)
    F, out = legs(dx, Rs, zf, dz)
    my_legs = 0.0
    for fl, f in out:
        r = np.array([fl[0] - dx, fl[1], zf])
        my_legs += r[2] * f[0] - r[0] * f[2]
    my = my_legs + zh * (-Th)
    GM = -T / 2 + np.pi * R**4 / 4 / vol - zg
    C55 = rho * g * vol * GM
    print(f"hawser {Th/1e3:6.0f} kN: offset {dx:7.3f} m, set-down {dz:6.3f} m (at rest {dz0:6.3f} m, "
          f"legs' pretension {-F0[2]/1e3:.0f} kN), legs' vertical pull {-F[2]/1e3:6.0f} kN, "
          f"M_y legs {my_legs/1e6:+.3f} hawser {-zh*Th/1e6:+.3f} MN m -> tilt {np.degrees(my/C55):+.2f} deg"
          f" (GM {GM:.2f} m, rho g V GM {C55/1e6:.2f} MN m/rad)")


if __name__ == "__main__":
    pulls = [float(a) * 1e3 for a in sys.argv[1:]] or [400e3, 700e3, 1000e3]
    print(f"chain: w {w:.1f} N/m, EA {EA/1e6:.0f} MN")
    for Th in pulls:
        design(16.0, 4.5, -1.0, 11.0, -4.5, 0.0, Th)
