"""Exact solution of the Riemann problem for the 1D Euler equations of an ideal gas.

A small, independent re-implementation of Toro (2009), "Riemann Solvers and Numerical
Methods for Fluid Dynamics", chapter 4 (the pressure function f(p) = f_L(p) + f_R(p) + du,
Newton iteration from the PVRS guess, sampling of the self-similar solution at S = (x-x0)/t),
with the vacuum-generation case of section 4.6. It is used as the reference for the probe
pressure histories of the shock-tube scenes; it deliberately shares no code with the Rust
solver, so that a bug there cannot hide in the reference.
"""

import math


class ExactRiemann:
    def __init__(self, left, right, gamma=1.4, x0=0.5):
        (self.rl, self.ul, self.pl), (self.rr, self.ur, self.pr) = left, right
        self.g = gamma
        self.x0 = x0
        g = gamma
        self.cl = math.sqrt(g * self.pl / self.rl)
        self.cr = math.sqrt(g * self.pr / self.rr)
        self.vacuum = 2.0 * (self.cl + self.cr) / (g - 1.0) <= self.ur - self.ul
        if not self.vacuum:
            self.ps, self.us = self._star()

    def _f(self, p, r, pk, c):
        g = self.g
        if p > pk:  # shock
            a = 2.0 / ((g + 1.0) * r)
            b = (g - 1.0) / (g + 1.0) * pk
            q = math.sqrt(a / (p + b))
            return (p - pk) * q, q * (1.0 - 0.5 * (p - pk) / (p + b))
        # rarefaction
        pr = p / pk
        f = 2.0 * c / (g - 1.0) * (pr ** ((g - 1.0) / (2.0 * g)) - 1.0)
        df = 1.0 / (r * c) * pr ** (-(g + 1.0) / (2.0 * g))
        return f, df

    def _star(self):
        g = self.g
        du = self.ur - self.ul
        ppv = 0.5 * (self.pl + self.pr) - 0.125 * du * (self.rl + self.rr) * (self.cl + self.cr)
        p = max(1e-12 * max(self.pl, self.pr), ppv)
        # Two-rarefaction guess when it applies (better for strong expansions).
        if ppv < min(self.pl, self.pr):
            z = (g - 1.0) / (2.0 * g)
            p = ((self.cl + self.cr - 0.5 * (g - 1.0) * du) / (self.cl / self.pl**z + self.cr / self.pr**z)) ** (1.0 / z)
        for _ in range(100):
            fl, dfl = self._f(p, self.rl, self.pl, self.cl)
            fr, dfr = self._f(p, self.rr, self.pr, self.cr)
            pn = p - (fl + fr + du) / (dfl + dfr)
            if pn < 0.0:
                pn = 1e-10 * p
            if abs(pn - p) <= 1e-14 * 0.5 * (pn + p):
                p = pn
                break
            p = pn
        fl, _ = self._f(p, self.rl, self.pl, self.cl)
        fr, _ = self._f(p, self.rr, self.pr, self.cr)
        u = 0.5 * (self.ul + self.ur) + 0.5 * (fr - fl)
        return p, u

    def sample(self, x, t):
        """(rho, u, p) at position x and time t > 0."""
        if t <= 0.0:
            return (self.rl, self.ul, self.pl) if x < self.x0 else (self.rr, self.ur, self.pr)
        return self.sample_s((x - self.x0) / t)

    def sample_s(self, s):
        g = self.g
        rl, ul, pl, cl = self.rl, self.ul, self.pl, self.cl
        rr, ur, pr, cr = self.rr, self.ur, self.pr, self.cr
        if self.vacuum:
            shl, stl = ul - cl, ul + 2.0 * cl / (g - 1.0)
            shr, str_ = ur + cr, ur - 2.0 * cr / (g - 1.0)
            if s <= shl:
                return rl, ul, pl
            if s < stl:
                return self._fan_left(s)
            if s <= str_:
                return 0.0, 0.5 * (stl + str_), 0.0
            if s < shr:
                return self._fan_right(s)
            return rr, ur, pr
        ps, us = self.ps, self.us
        if s <= us:  # left of the contact
            if ps > pl:  # left shock
                sl = ul - cl * math.sqrt((g + 1.0) / (2.0 * g) * ps / pl + (g - 1.0) / (2.0 * g))
                if s <= sl:
                    return rl, ul, pl
                r = rl * (ps / pl + (g - 1.0) / (g + 1.0)) / ((g - 1.0) / (g + 1.0) * ps / pl + 1.0)
                return r, us, ps
            shl = ul - cl
            cs = cl * (ps / pl) ** ((g - 1.0) / (2.0 * g))
            stl = us - cs
            if s <= shl:
                return rl, ul, pl
            if s > stl:
                return rl * (ps / pl) ** (1.0 / g), us, ps
            return self._fan_left(s)
        if ps > pr:  # right shock
            sr = ur + cr * math.sqrt((g + 1.0) / (2.0 * g) * ps / pr + (g - 1.0) / (2.0 * g))
            if s >= sr:
                return rr, ur, pr
            r = rr * (ps / pr + (g - 1.0) / (g + 1.0)) / ((g - 1.0) / (g + 1.0) * ps / pr + 1.0)
            return r, us, ps
        shr = ur + cr
        cs = cr * (ps / pr) ** ((g - 1.0) / (2.0 * g))
        str_ = us + cs
        if s >= shr:
            return rr, ur, pr
        if s < str_:
            return rr * (ps / pr) ** (1.0 / g), us, ps
        return self._fan_right(s)

    def _fan_left(self, s):
        g, rl, ul, pl, cl = self.g, self.rl, self.ul, self.pl, self.cl
        c = 2.0 / (g + 1.0) * (cl + 0.5 * (g - 1.0) * (ul - s))
        u = 2.0 / (g + 1.0) * (cl + 0.5 * (g - 1.0) * ul + s)
        r = rl * (c / cl) ** (2.0 / (g - 1.0))
        return r, u, pl * (c / cl) ** (2.0 * g / (g - 1.0))

    def _fan_right(self, s):
        g, rr, ur, pr, cr = self.g, self.rr, self.ur, self.pr, self.cr
        c = 2.0 / (g + 1.0) * (cr - 0.5 * (g - 1.0) * (ur - s))
        u = 2.0 / (g + 1.0) * (-cr + 0.5 * (g - 1.0) * ur + s)
        r = rr * (c / cr) ** (2.0 / (g - 1.0))
        return r, u, pr * (c / cr) ** (2.0 * g / (g - 1.0))


# Toro (2009) Table 4.1 and the scene defaults of src/scenes.rs (x0 = 0.5, gamma = 1.4).
SCENES = {
    "sod": ((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), 0.25),
    "sjogreen": ((1.0, -2.0, 0.4), (1.0, 2.0, 0.4), 0.15),
    "blast_left": ((1.0, 0.0, 1000.0), (1.0, 0.0, 0.01), 0.012),
    "blast_right": ((1.0, 0.0, 0.01), (1.0, 0.0, 100.0), 0.035),
    "collision": ((5.99924, 19.5975, 460.894), (5.99242, -6.19633, 46.0950), 0.035),
    # the `riemann` scene with its default states (Sod's)
    "riemann": ((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), 0.2),
}

# Toro's Table 4.2 star states (p*, u*), to check this sampler itself.
TORO_STAR = {
    "sod": (0.30313, 0.92745),
    "sjogreen": (0.00189, 0.00000),
    "blast_left": (460.894, 19.5975),
    "blast_right": (46.0950, -6.19633),
    "collision": (1691.64, 8.68975),
}
