/*
 * blast1d.c -- independent reference: 1D spherical Lagrangian hydrocode
 *              (staggered von Neumann-Richtmyer, compatible energy, PC time)
 *
 * Build:  gcc -O2 -std=c99 -o blast1d blast1d.c -lm
 * Usage:  ./blast1d mode Nc alpha cq cl cfl rmax tend prefix
 *   mode 0 : 1 kg TNT, JWL products at rest (rho0=1630, E0=7e9 J/m3) in air
 *   mode 1 : ideal-gas (gamma=1.4) "balloon", rho=1.225, same radius, same energy
 *   mode 2 : Sedov point blast verification (rho=1, E=1, gamma=1.4, t=1)
 *   mode 4 : as mode 0, with equilibrium air instead of the gamma = 1.4 gas (see eos_air())
 *   mode 5 : as mode 3, with equilibrium air
 *   Environment AB_Q, AB_T1, AB_T2 (J/m3 of charge, s, s; modes 0, 3, 4, 5): afterburning
 *            stand-in, energy AB_Q per unit charge volume added to the charge zones at a
 *            constant rate over [AB_T1, AB_T2] (after each corrector, the overlap of the
 *            step with the window), as LS-DYNA's / Radioss' linear JWL afterburn option;
 *            the reported energy drift then includes it (AB_Q / E0).
 *   mode 3 : as mode 0, but the charge is DETONATED from the centre by a programmed
 *            burn (Wilkins / LS-DYNA *MAT_HIGH_EXPLOSIVE_BURN), D = 6930 m/s:
 *            unburnt explosive at rho0=1630, at rest, e = E0/rho0 (all energy present
 *            from t=0, so total energy is conserved exactly as in mode 0);
 *            zone j lighting time t_l = r_centre,j / D;
 *            p = F p_JWL(rho,e),  F = min(1, max(F1,F2)),
 *              F1 = (t - t_l) D / (1.5 dr_j)  for t > t_l, else 0,
 *              F2 = (1 - V)/(1 - V_CJ),  V = rho0/rho,  V_CJ = 1 - p_CJ/(rho0 D^2) = 0.7320
 *                   (p_CJ = 21 GPa); F2 clipped at >= 0;  once F = 1 it stays 1.
 *            The sound speed used (time step, linear q) is the unscaled JWL c; for an
 *            unburnt zone the time step also satisfies dt <= cfl dr / D.
 *            Extra output prefix_det.txt: per charge zone r, t(p first >= p_CJ/2),
 *            t(F=1), max p, max (p+q).
 *
 * Equations (Lagrangian, spherical, mass coordinate m):
 *   dr/dt = u
 *   du/dt = -4 pi r^2 d(p+q)/dm
 *   de/dt = -(p+q) dV/dt          (V = 1/rho specific volume)
 *   EOS  p = f(rho) + g(rho) e    (both EOS used here are linear in e)
 *
 * Discretisation (staggered):
 *   nodes i=0..N: r_i, u_i, node mass M_i = (m_{i-1/2}+m_{i+1/2})/2
 *   zones j=0..N-1 between nodes j, j+1: m_j, rho_j = m_j / (4pi/3 (r_{j+1}^3-r_j^3)), e_j, p_j, q_j
 *   node force  F_i = A(r_i) (P_{i-1} - P_i),  A = 4 pi r^2,  P = p+q
 *   artificial viscosity (zone), du_j = u_{j+1}-u_j:
 *       q_j = rho_j (cq^2 du_j^2 - cl c_j du_j)   if du_j < 0, else 0
 *   time integration: predictor-corrector (Caramana et al. 1998 compatible form)
 *     predictor (dt/2): u_h = u^n + dt/2 F^n/M, r_h = r^n + dt/2 (u^n+u_h)/2,
 *                       e_h = e^n - (P^n/m)(V(r_h)-V(r^n)),  p_h = EOS, q_h(u_h)
 *     corrector (dt)  : F_h from P_h at r_h;  u^{n+1} = u^n + dt F_h/M
 *                       ubar = (u^n+u^{n+1})/2 ; r^{n+1} = r^n + dt ubar
 *                       e^{n+1} = e^n - dt P_h,j [A(r_h,j+1) ubar_{j+1} - A(r_h,j) ubar_j] / m_j
 *     => sum_i M_i (u^{n+1}^2-u^n^2)/2 = dt sum_i F_h,i ubar_i = -sum_j m_j (e^{n+1}-e^n)
 *        i.e. total energy is conserved to round-off (the work term is the
 *        discrete (p+q)dV consistent with the forces).
 *   time step: dt = CFL * min_j dr_j / ( (1+cl) c_j + 2 cq^2 |du_j| ), growth <= 5%/step
 *   boundaries: u_0 = 0 (centre, A=0), u_N = 0 (rigid outer wall)
 *   Quiescent ambient zones beyond the disturbance are exactly at rest and are skipped
 *   (active window extended 12 zones ahead of any disturbance; pure speed-up).
 *   Optional conservative merging of thin, non-compressing air zones (fmerge, see merge_zone()).
 *
 * JWL (LLNL TNT), V = rho0/rho, E = rho0 e (energy per initial volume):
 *   p = A(1-w/(R1 V))exp(-R1 V) + B(1-w/(R2 V))exp(-R2 V) + w rho e
 *   c^2 = (dp/drho)_e + (p/rho^2)(dp/de)_rho
 *       = -f'(V) V/rho + w e + w p/rho
 *   f'(V) = A exp(-R1V)[w/(R1V^2) - R1 + w/V] + B exp(-R2V)[w/(R2V^2) - R2 + w/V]
 * Ideal gas: p = (g-1) rho e, c^2 = g p / rho.
 *
 * Probes at fixed Eulerian radii (1, 1.5, 2, 3, 5, 7, 10, 15, 20, 30, 40 m; with the
 * environment variable NEAR set: 0.2, 0.3, 0.4, 0.5, 0.7, 1, 1.5 m): p linearly
 * interpolated between the two zone centres bracketing R, every time step.  Per probe: peak dp, arrival t_a
 * (first dp > 1e-3 p0, interpolated), positive duration (first later dp<=0,
 * interpolated), positive impulse (trapezoid).
 */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
#include <time.h>

#define PI 3.14159265358979323846
/* JWL LLNL TNT */
static const double JA = 371.2e9, JB = 3.231e9, JR1 = 4.15, JR2 = 0.95, JW = 0.30, JRHO0 = 1630.0;
static double GAM = 1.4;

static int N;                 /* zones */
static double *r, *u, *M, *rh, *uh, *ub, *F;
static double *m, *rho, *e, *p, *q, *c, *einit, *ph, *qh, *eh, *rhoh, *ch;
static int *mat;              /* 0 = ideal gas, 1 = JWL, 2 = JWL with programmed burn (mode 3) */
/* ---- programmed burn (mode 3) ---- */
static const double DDET = 6930.0, PCJ = 21.0e9;   /* LLNL TNT CJ detonation speed, CJ pressure */
static double VCJ;            /* CJ relative volume, 1 - PCJ/(rho0 D^2) */
static double *tlight, *Fb, *drb;  /* per charge zone: lighting time, burn fraction (stored at t^n), width */
static double tburn;          /* time at which the burn fraction is evaluated in eosz() */
static double cq2, cl;

static inline double vol(double ri, double ro) { return (4.0 * PI / 3.0) * (ro * ro * ro - ri * ri * ri); }
static inline double area(double rr) { return 4.0 * PI * rr * rr; }


/* ---- equilibrium air (modes 4, 5): 0.79 N2 + 0.21 O2 by moles, each molecule with
 * translation + rotation (5/2 kT) and a harmonic vibration (theta_v N2 3390 K, O2 2270 K),
 * dissociated in equilibrium by Lighthill's ideal-dissociating-gas law per element,
 *     a^2 / (1 - a) = (rho_d / rho_X) exp(-theta_d / T),
 * rho_X the element's partial density, rho_d 1.3e5 (N2) and 1.5e5 kg/m3 (O2), theta_d
 * 113000 and 59500 K (Vincenti & Kruger's values); atoms 3/2 kT, each dissociation costs
 * k theta_d. No NO, no ionisation, no electronic excitation (so above about 9000 K it is
 * only indicative). p = rho (R_u/M) T (1 + 0.79 a_N + 0.21 a_O); T from e by a safeguarded
 * Newton iteration; c^2 = (1 + p/(rho e)) p/rho (exact for a gamma-law gas; here it only
 * sets the time step and the linear viscosity). At 287 K it is the gamma = 1.4 gas to
 * 1e-5 in e. ---- */
static int REALAIR = 0;
static double ABQ = 0, AB1 = 0, AB2 = 1;
static const double RU = 8.314462618, MAIR = 0.0288494;  /* 0.79 N2 + 0.21 O2 */
static const double TVN = 3390.0, TVO = 2270.0, TDN = 113000.0, TDO = 59500.0;
static const double RDN = 1.3e5, RDO = 1.5e5;             /* Lighthill rho_d, kg/m3 */
static const double YO = 0.21 * 31.9988 / 28.8494, YN = 0.79 * 28.0134 / 28.8494;
static inline double dissoc(double rhoX, double rd, double td, double T)
{   /* a^2/(1-a) = K,  K = (rd/rhoX) exp(-td/T) */
    double K = (rd / rhoX) * exp(-td / T);
    if (K < 1e-300) return 0.0;
    return 0.5 * (-K + sqrt(K * K + 4.0 * K));
}
static inline double vibe(double tv, double T) { double x = tv / T; return x > 700 ? 0.0 : tv / expm1(x); }
static void air_state(double d, double T, double *e, double *pp)
{
    double aN = dissoc(YN * d, RDN, TDN, T), aO = dissoc(YO * d, RDO, TDO, T);
    double n = RU / MAIR;
    *e = n * (0.79 * (1 - aN) * (2.5 * T + vibe(TVN, T)) + 0.21 * (1 - aO) * (2.5 * T + vibe(TVO, T))
              + 1.5 * T * (1.58 * aN + 0.42 * aO) + 0.79 * aN * TDN + 0.21 * aO * TDO);
    *pp = d * n * T * (1.0 + 0.79 * aN + 0.21 * aO);
}
static void eos_air(double d, double en, double *pp, double *cc)
{
    double n = RU / MAIR;
    double T = en / (2.5 * n);
    if (T < 1.0) T = 1.0;
    double lo = 1.0, hi = T;   /* e(T) >= 2.5 n T, so T <= en/(2.5n) */
    double ei, pi;
    for (int it = 0; it < 100; it++) {
        air_state(d, T, &ei, &pi);
        double f = ei - en;
        if (fabs(f) <= 1e-12 * en) break;
        if (f > 0) hi = T; else lo = T;
        double e2, p2; double dT = 1e-6 * T;
        air_state(d, T + dT, &e2, &p2);
        double Tn = T - f * dT / (e2 - ei);
        if (!(Tn > lo && Tn < hi)) Tn = 0.5 * (lo + hi);
        if (hi - lo < 1e-12 * T) { T = Tn; break; }
        T = Tn;
    }
    air_state(d, T, &ei, &pi);
    *pp = pi;
    double c2 = (1.0 + pi / (d * en)) * pi / d;
    *cc = sqrt(c2 > 1e-30 ? c2 : 1e-30);
}
static void eos(int mt, double d, double en, double *pp, double *cc)
{
    if (mt == 0 && REALAIR) { eos_air(d, en, pp, cc); return; }
    if (mt == 0) {
        double pr = (GAM - 1.0) * d * en;
        *pp = pr;
        double c2 = GAM * pr / d;
        *cc = sqrt(c2 > 1e-30 ? c2 : 1e-30);
    } else {
        double V = JRHO0 / d;
        double x1 = exp(-JR1 * V), x2 = exp(-JR2 * V);
        double f = JA * (1.0 - JW / (JR1 * V)) * x1 + JB * (1.0 - JW / (JR2 * V)) * x2;
        double pr = f + JW * d * en;
        double fp = JA * x1 * (JW / (JR1 * V * V) - JR1 + JW / V) + JB * x2 * (JW / (JR2 * V * V) - JR2 + JW / V);
        double c2 = -fp * V / d + JW * en + JW * pr / d;
        *pp = pr;
        *cc = sqrt(c2 > 1e-30 ? c2 : 1e-30);
    }
}

/* EOS of zone j: for burning explosive (mat 2) p = F * p_JWL, F evaluated at time tburn */
static double burnF(int j, double d)
{
    if (Fb[j] >= 1.0) return 1.0;                       /* once burnt, stays burnt */
    double F1 = (tburn > tlight[j]) ? (tburn - tlight[j]) * DDET / (1.5 * drb[j]) : 0.0;
    double V = JRHO0 / d;
    double F2 = (1.0 - V) / (1.0 - VCJ);
    if (F2 < 0) F2 = 0;
    double Fv = F1 > F2 ? F1 : F2;
    return Fv > 1.0 ? 1.0 : Fv;
}
static void eosz(int j, double d, double en, double *pp, double *cc)
{
    if (mat[j] == 2) {
        eos(1, d, en, pp, cc);
        *pp *= burnF(j, d);       /* c left at the full JWL value (conservative dt, q) */
    } else eos(mat[j], d, en, pp, cc);
}

static inline double visc(double d, double cs, double du)
{
    if (du >= 0.0) return 0.0;
    return d * (cq2 * du * du - cl * cs * du);
}

#define NPROBE 11
/* Probe radii (m, = Z for 1 kg): the far set, or with the environment variable NEAR=1 the
   near field (the first seven used). */
static const double PR_FAR[NPROBE] = {1, 1.5, 2, 3, 5, 7, 10, 15, 20, 30, 40};
static const double PR_NEAR[NPROBE] = {0.2, 0.3, 0.4, 0.5, 0.7, 1, 1.5, 0, 0, 0, 0};
static const double *PR = PR_FAR;
typedef struct {
    int k;            /* zone index: centre_k <= R < centre_{k+1} */
    int state;        /* 0 wait, 1 positive phase, 2 done */
    double tprev, dpprev, peak, ta, tend, imp, tpeak;
} Probe;

static double r0init(int i, double rc, int Nc) { return rc * i / Nc; }   /* initial node radius in the charge */
static double zc(int j) { return 0.5 * (r[j] + r[j + 1]); }

static double probe_p(Probe *pb, double R)
{
    while (pb->k > 0 && zc(pb->k) > R) pb->k--;
    while (pb->k < N - 2 && zc(pb->k + 1) <= R) pb->k++;
    int k = pb->k;
    double x0 = zc(k), x1 = zc(k + 1);
    double w = (R - x0) / (x1 - x0);
    if (w < 0) w = 0;
    if (w > 1) w = 1;
    return (1 - w) * p[k] + w * p[k + 1];
}

/* ---------- conservative zone merging (air only) ----------
 * Very hot, thin air shells next to the contact (Lagrangian zones of tiny mass
 * expanded to large radius) throttle the time step.  Two adjacent ideal-gas
 * zones j, j+1 (not in a shock: q=0 for both) whose width is below
 * fmerge * design spacing max(dr_c, alpha r) are merged: node j+1 removed;
 * mass, internal energy summed; the removed node's momentum shared between
 * the neighbours j, j+2 (in proportion to the added node mass) and the kinetic
 * energy lost in that averaging is added to the merged zone's internal energy,
 * so total energy stays exactly conserved.  The Eulerian spacing never
 * becomes coarser than ~ the design spacing of the initial mesh.          */
static Probe *gpb; static int gnp;
static void merge_zone(int j)
{
    double mj = m[j], mk = m[j + 1], mn = mj + mk;
    double Mj = M[j], Mk = M[j + 1], Ml = M[j + 2];
    double KEold = 0.5 * (Mj * u[j] * u[j] + Mk * u[j + 1] * u[j + 1] + Ml * u[j + 2] * u[j + 2]);
    double Mjn = Mj + 0.5 * mk, Mln = Ml + 0.5 * mj;
    double ujn = (Mj * u[j] + 0.5 * mk * u[j + 1]) / Mjn;
    double uln = (Ml * u[j + 2] + 0.5 * mj * u[j + 1]) / Mln;
    double KEnew = 0.5 * (Mjn * ujn * ujn + Mln * uln * uln);
    double en = (mj * e[j] + mk * e[j + 1] + (KEold - KEnew)) / mn;
    double ein = (mj * einit[j] + mk * einit[j + 1]) / mn;
    M[j] = Mjn; M[j + 2] = Mln; u[j] = ujn; u[j + 2] = uln;
    m[j] = mn; e[j] = en; einit[j] = ein; q[j] = 0;
    /* remove node j+1 */
    size_t nn = (size_t)(N - j - 1);
    memmove(r + j + 1, r + j + 2, nn * sizeof(double));
    memmove(u + j + 1, u + j + 2, nn * sizeof(double));
    memmove(M + j + 1, M + j + 2, nn * sizeof(double));
    /* remove zone j+1 */
    size_t nz = (size_t)(N - j - 2);
    memmove(m + j + 1, m + j + 2, nz * sizeof(double));
    memmove(rho + j + 1, rho + j + 2, nz * sizeof(double));
    memmove(e + j + 1, e + j + 2, nz * sizeof(double));
    memmove(p + j + 1, p + j + 2, nz * sizeof(double));
    memmove(q + j + 1, q + j + 2, nz * sizeof(double));
    memmove(c + j + 1, c + j + 2, nz * sizeof(double));
    memmove(einit + j + 1, einit + j + 2, nz * sizeof(double));
    memmove(mat + j + 1, mat + j + 2, nz * sizeof(int));
    N--;
    rho[j] = m[j] / vol(r[j], r[j + 1]);
    eos(mat[j], rho[j], e[j], &p[j], &c[j]);
    for (int k = 0; k < gnp; k++) if (gpb[k].k > j) gpb[k].k--;
}

int main(int argc, char **argv)
{
    if (argc < 10) {
        fprintf(stderr, "usage: %s mode Nc alpha cq cl cfl rmax tend prefix [fmerge]\n", argv[0]);
        return 1;
    }
    int mode = atoi(argv[1]);
    if (getenv("AB_Q")) { ABQ = atof(getenv("AB_Q")); AB1 = atof(getenv("AB_T1")); AB2 = atof(getenv("AB_T2")); }
    if (mode == 4 || mode == 5) { REALAIR = 1; mode = (mode == 4) ? 0 : 3; }
    int Nc = atoi(argv[2]);
    double alpha = atof(argv[3]);
    double cq = atof(argv[4]);
    cl = atof(argv[5]);
    double cfl = atof(argv[6]);
    double rmax = atof(argv[7]);
    double tend = atof(argv[8]);
    const char *prefix = argv[9];
    cq2 = cq * cq;
    double fmerge = (argc > 10) ? atof(argv[10]) : 0.0;   /* 0 = no merging */
    long nmerge = 0;

    /* ---------- problem data ---------- */
    double rc, rho_in, e_in, rho_out, p_out;
    int mat_in;
    if (mode == 2) {                       /* Sedov: E=1 in the first Nc zones of a uniform mesh */
        rc = rmax / 400.0 * Nc;            /* Nc zones of width rmax/400 */
        rho_in = 1.0;
        rho_out = 1.0;
        p_out = 1e-6;
        mat_in = 0;
        e_in = 1.0 / (rho_in * vol(0, rc));
        alpha = 0.0;
    } else {
        rc = pow(3.0 / (4.0 * PI * 1630.0), 1.0 / 3.0);
        rho_out = 1.225;
        p_out = 101325.0;
        if (mode == 0 || mode == 3) {
            rho_in = 1630.0;
            e_in = 7.0e9 / 1630.0;         /* E0/rho0 = 4.294e6 J/kg */
            mat_in = (mode == 3) ? 2 : 1;
        } else {
            rho_in = 1.225;                /* balloon: same total internal energy 4.294e6 J */
            e_in = (7.0e9 / 1630.0) / (rho_in * vol(0, rc));
            mat_in = 0;
        }
    }
    double drc = rc / Nc;

    /* ---------- mesh: count zones ---------- */
    int cap = 1000;
    double *rtmp = malloc(sizeof(double) * cap);
    int n = 0;
    rtmp[0] = 0.0;
    for (int j = 1; j <= Nc; j++) rtmp[j] = rc * j / Nc;
    n = Nc;
    double dr = drc;
    while (rtmp[n] < rmax - 1e-12) {
        double target = alpha * rtmp[n];
        if (target < drc) target = drc;
        double dn = target;
        if (dn > 1.02 * dr) dn = 1.02 * dr;  /* neighbour ratio limit */
        dr = dn;
        if (n + 2 >= cap) { cap *= 2; rtmp = realloc(rtmp, sizeof(double) * cap); }
        rtmp[n + 1] = rtmp[n] + dr;
        n++;
    }
    N = n;
    r = malloc(sizeof(double) * (N + 1)); u = calloc(N + 1, sizeof(double));
    M = calloc(N + 1, sizeof(double)); rh = malloc(sizeof(double) * (N + 1));
    uh = calloc(N + 1, sizeof(double)); ub = calloc(N + 1, sizeof(double));
    F = calloc(N + 1, sizeof(double));
    m = malloc(sizeof(double) * N); rho = malloc(sizeof(double) * N); e = malloc(sizeof(double) * N);
    p = malloc(sizeof(double) * N); q = calloc(N, sizeof(double)); c = malloc(sizeof(double) * N);
    einit = malloc(sizeof(double) * N); ph = malloc(sizeof(double) * N); qh = calloc(N, sizeof(double));
    eh = malloc(sizeof(double) * N); rhoh = malloc(sizeof(double) * N); ch = malloc(sizeof(double) * N);
    mat = malloc(sizeof(int) * N);
    /* programmed burn data (charge zones only; merging never touches j < Nc) */
    tlight = calloc(Nc, sizeof(double)); Fb = calloc(Nc, sizeof(double)); drb = calloc(Nc, sizeof(double));
    double *det_t50 = malloc(sizeof(double) * Nc), *det_tF1 = malloc(sizeof(double) * Nc);
    double *det_pmax = calloc(Nc, sizeof(double)), *det_Pmax = calloc(Nc, sizeof(double));
    VCJ = 1.0 - PCJ / (JRHO0 * DDET * DDET);
    memcpy(r, rtmp, sizeof(double) * (N + 1));
    free(rtmp);
    for (int j = 0; j < Nc; j++) {
        drb[j] = r[j + 1] - r[j];
        tlight[j] = 0.5 * (r[j] + r[j + 1]) / DDET;      /* central point initiation */
        Fb[j] = 0.0; det_t50[j] = NAN; det_tF1[j] = NAN;
    }
    tburn = 0.0;
    r[N] = r[N];

    double e_out = p_out / ((GAM - 1.0) * rho_out);
    if (REALAIR) {
        double T0 = p_out / (rho_out * RU / MAIR), pt;
        air_state(rho_out, T0, &e_out, &pt);
        fprintf(stderr, "real air: T0 %.2f K e0 %.6e p %.3f\n", T0, e_out, pt);
    }
    double pamb, camb;
    eos(0, rho_out, e_out, &pamb, &camb);   /* ambient pressure as the EOS returns it */
    for (int j = 0; j < N; j++) {
        double V = vol(r[j], r[j + 1]);
        if (j < Nc) { mat[j] = mat_in; rho[j] = rho_in; e[j] = e_in; }
        else { mat[j] = 0; rho[j] = rho_out; e[j] = e_out; }
        m[j] = rho[j] * V;
        eosz(j, rho[j], e[j], &p[j], &c[j]);
        einit[j] = e[j];
        ph[j] = p[j]; qh[j] = 0; rhoh[j] = rho[j]; eh[j] = e[j]; ch[j] = c[j];
    }
    for (int i = 0; i <= N; i++) {
        M[i] = 0.5 * ((i > 0 ? m[i - 1] : 0) + (i < N ? m[i] : 0));
        rh[i] = r[i];
    }
    double mass_in = 0; for (int j = 0; j < Nc; j++) mass_in += m[j];
    double Ein = 0; for (int j = 0; j < Nc; j++) Ein += m[j] * e[j];
    if (mode == 3) fprintf(stderr, "programmed burn: D %.1f p_CJ %.3e V_CJ %.5f t_burn(r_c) %.3e s\n", DDET, PCJ, VCJ, rc / DDET);
    fprintf(stderr, "mode %d Nc %d alpha %g N %d rc %.6f dr_c %.3e M_in %.6f E_in %.6e p_in %.4e p_amb %.6f\n",
            mode, Nc, alpha, N, rc, drc, mass_in, Ein, p[0], pamb);

    /* ---------- probes ---------- */
    Probe pb[NPROBE];
    if (getenv("NEAR")) PR = PR_NEAR;
    int np = (mode == 2) ? 0 : (PR == PR_NEAR ? 7 : NPROBE);
    gpb = pb; gnp = np;
    for (int k = 0; k < np; k++) {
        memset(&pb[k], 0, sizeof(Probe));
        pb[k].k = 0;
        pb[k].peak = -1e30;
        (void)probe_p(&pb[k], PR[k]);
    }
    double thr = 1e-3 * 101325.0;
    char fn[512];
    snprintf(fn, sizeof fn, "%s_hist.txt", prefix);
    FILE *fh = (np > 0) ? fopen(fn, "w") : NULL;
    double hist_dt = 5e-6, t_hist = 0.0;

    /* ---------- time loop ---------- */
    int nact = Nc + 12; if (nact > N) nact = N;   /* zones 0..nact-1 updated, nodes 1..nact-1 */
    double t = 0, dt = 1e-30, dtprev = -1;
    long step = 0;
    double rcontact_max = rc;
    clock_t c0 = clock();
    double dEmax = 0;
    double tol_p = 1e-9 * pamb, tol_u = 1e-9;
    while (t < tend) {
        /* time step */
        double dtc = 1e30; int jmin = 0;
        for (int j = 0; j < nact; j++) {
            double drj = r[j + 1] - r[j];
            double du = u[j + 1] - u[j]; du = du < 0 ? -du : 0;
            double s = (1.0 + cl) * c[j] + 2.0 * cq2 * du;
            if (mat[j] == 2 && Fb[j] < 1.0 && s < DDET) s = DDET;   /* burn front moves < cfl zone/step */
            double d = drj / s;
            if (d < dtc) { dtc = d; jmin = j; }
        }
        dt = cfl * dtc;
        if (dtprev > 0 && dt > 1.05 * dtprev) dt = 1.05 * dtprev;
        if (t + dt > tend) dt = tend - t;
        dtprev = dt;

        /* q at time n */
        for (int j = 0; j < nact; j++) q[j] = visc(rho[j], c[j], u[j + 1] - u[j]);
        /* predictor: half step (node nact is a fixed, undisturbed node) */
        if (nact <= N) { rh[nact] = r[nact]; uh[nact] = u[nact]; ub[nact] = u[nact]; }
        rh[0] = r[0]; uh[0] = ub[0] = 0.0;
        for (int i = 1; i < nact; i++) {
            double Fi = area(r[i]) * ((p[i - 1] + q[i - 1]) - (p[i] + q[i]));
            uh[i] = u[i] + 0.5 * dt * Fi / M[i];
            rh[i] = r[i] + 0.5 * dt * 0.5 * (u[i] + uh[i]);
        }
        for (int j = 0; j < nact; j++) {
            double V0 = vol(r[j], r[j + 1]), V1 = vol(rh[j], rh[j + 1]);
            eh[j] = e[j] - (p[j] + q[j]) * (V1 - V0) / m[j];
            rhoh[j] = m[j] / V1;
            tburn = t + 0.5 * dt;
            eosz(j, rhoh[j], eh[j], &ph[j], &ch[j]);
            qh[j] = visc(rhoh[j], ch[j], uh[j + 1] - uh[j]);
        }
        /* corrector: full step with half-step forces */
        for (int i = 1; i < nact; i++) {
            double Fi = area(rh[i]) * ((ph[i - 1] + qh[i - 1]) - (ph[i] + qh[i]));
            double un = u[i] + dt * Fi / M[i];
            ub[i] = 0.5 * (u[i] + un);
            u[i] = un;
        }
        for (int j = 0; j < nact; j++) {
            double w = (ph[j] + qh[j]) * (area(rh[j + 1]) * ub[j + 1] - area(rh[j]) * ub[j]);
            e[j] -= dt * w / m[j];
        }
        if (ABQ > 0) {
            double lo = t > AB1 ? t : AB1, hi = (t + dt) < AB2 ? (t + dt) : AB2;
            if (hi > lo) for (int j = 0; j < Nc; j++) e[j] += (ABQ / 1630.0) * (hi - lo) / (AB2 - AB1);
        }
        for (int i = 1; i < nact; i++) r[i] += dt * ub[i];
        tburn = t + dt;
        for (int j = 0; j < nact; j++) {
            rho[j] = m[j] / vol(r[j], r[j + 1]);
            eosz(j, rho[j], e[j], &p[j], &c[j]);
            if (mat[j] == 2) {                     /* store burn fraction at t^{n+1}; diagnostics */
                if (Fb[j] < 1.0) { Fb[j] = burnF(j, rho[j]); if (Fb[j] >= 1.0 && isnan(det_tF1[j])) det_tF1[j] = t + dt; }
                if (isnan(det_t50[j]) && p[j] >= 0.5 * PCJ) det_t50[j] = t + dt;
                if (p[j] > det_pmax[j]) det_pmax[j] = p[j];
                double qq = visc(rho[j], c[j], u[j + 1] - u[j]);
                if (p[j] + qq > det_Pmax[j]) det_Pmax[j] = p[j] + qq;
            }
        }
        t += dt;
        step++;
        if (r[Nc] > rcontact_max) rcontact_max = r[Nc];

        /* extend active window */
        {
            int jd = -1;
            int jlo = nact - 12; if (jlo < 0) jlo = 0;
            for (int j = nact - 1; j >= jlo; j--)
                if (fabs(p[j] - pamb) > tol_p || fabs(u[j]) > tol_u) { jd = j; break; }
            if (jd >= 0) { nact = jd + 12; if (nact > N) nact = N; }
        }

        /* zone merging of thin, non-shocked air zones */
        if (fmerge > 0 && step % 4 == 0) {
            for (int j = Nc; j < nact - 4; j++) {
                if (mat[j] != 0 || mat[j + 1] != 0) continue;
                double des = alpha * r[j]; if (des < drc) des = drc;
                if (r[j + 1] - r[j] < fmerge * des && q[j] == 0.0 && q[j + 1] == 0.0 &&
                    (u[j + 1] - u[j]) >= 0.0 && (u[j + 2] - u[j + 1]) >= 0.0 && (u[j+3]-u[j+2]) >= 0.0) {
                    merge_zone(j); nact--; nmerge++;
                }
            }
        }

        /* probes */
        for (int k = 0; k < np; k++) {
            Probe *P = &pb[k];
            double dp = probe_p(P, PR[k]) - 101325.0;
            if (dp > P->peak) { P->peak = dp; P->tpeak = t; }
            if (P->state == 0 && dp > thr) {
                double f = (thr - P->dpprev) / (dp - P->dpprev);
                P->ta = P->tprev + f * (t - P->tprev);
                P->imp = 0.5 * (thr + dp) * (t - P->ta);
                P->state = 1;
            } else if (P->state == 1) {
                if (dp <= 0) {
                    double f = P->dpprev / (P->dpprev - dp);
                    double tz = P->tprev + f * (t - P->tprev);
                    P->imp += 0.5 * P->dpprev * (tz - P->tprev);
                    P->tend = tz;
                    P->state = 2;
                } else P->imp += 0.5 * (P->dpprev + dp) * (t - P->tprev);
            }
            P->tprev = t; P->dpprev = dp;
        }
        if (fh && t >= t_hist) {
            fprintf(fh, "%.7e", t);
            for (int k = 0; k < np; k++) fprintf(fh, " %.6e", pb[k].dpprev);
            fprintf(fh, "\n");
            t_hist += hist_dt;
        }
        if (step % 200000 == 0 || t >= tend) {
            double Ek = 0, dEi = 0;
            for (int i = 0; i <= N; i++) Ek += 0.5 * M[i] * u[i] * u[i];
            for (int j = 0; j < N; j++) dEi += m[j] * (e[j] - einit[j]);
            double dE = (Ek + dEi) / Ein;
            if (fabs(dE) > dEmax) dEmax = fabs(dE);
            fprintf(stderr, "step %ld t %.6e dt %.3e nact %d rcont %.4f KE/E0 %.5f dE/E0 %.3e | jmin %d r %.4f dr %.3e c %.1f rho %.3e\n",
                    step, t, dt, nact, r[Nc], Ek / Ein, dE, jmin, r[jmin], r[jmin+1]-r[jmin], c[jmin], rho[jmin]);
        }
    }
    double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (fh) fclose(fh);

    /* ---------- output ---------- */
    double Ek = 0, dEi = 0;
    for (int i = 0; i <= N; i++) Ek += 0.5 * M[i] * u[i] * u[i];
    for (int j = 0; j < N; j++) dEi += m[j] * (e[j] - einit[j]);
    double dE = (Ek + dEi) / Ein;
    snprintf(fn, sizeof fn, "%s_summary.txt", prefix);
    FILE *fs = fopen(fn, "w");
    fprintf(fs, "# mode %d Nc %d alpha %g cq %g cl %g cfl %g rmax %g tend %g N %d steps %ld cpu_s %.1f\n",
            mode, Nc, alpha, cq, cl, cfl, rmax, tend, N, step, cpu);
    fprintf(fs, "# fmerge %g merges %ld final N %d\n", fmerge, nmerge, N);
    fprintf(fs, "# energy drift (E(t)-E(0))/E_charge = %.3e  (max sampled %.3e); max contact radius %.4f m\n",
            dE, dEmax, rcontact_max);
    if (mode == 2) {
        /* Sedov: shock = zone of max pressure; also max density */
        int jm = 0; double pm = 0, dm = 0; int jd = 0;
        for (int j = 0; j < N; j++) { if (p[j] > pm) { pm = p[j]; jm = j; } if (rho[j] > dm) { dm = rho[j]; jd = j; } }
        /* half-density-jump crossing (outermost zone with rho > 3.5) */
        int jh = 0; for (int j = 0; j < N; j++) if (rho[j] > 3.5) jh = j;
        double rsh = zc(jh);
        if (jh + 1 < N) { double f = (rho[jh] - 3.5) / (rho[jh] - rho[jh + 1]); rsh = zc(jh) + f * (zc(jh + 1) - zc(jh)); }
        double rth = 1.0328 * pow(1.0 * tend * tend / 1.0, 0.2);
        fprintf(fs, "Sedov t=%g: r(max p)=%.5f r(max rho)=%.5f r(rho=3.5 crossing)=%.5f  theory R=%.5f  rho_max=%.3f (6)  p_max=%.4f\n",
                tend, zc(jm), zc(jd), rsh, rth, dm, pm);
        /* theory post-shock p = 2/(g+1) rho0 D^2, D = 0.4 R/t */
        double D = 0.4 * rth / tend;
        fprintf(fs, "theory p_shock=%.4f\n", 2.0 / (GAM + 1) * D * D);
        snprintf(fn, sizeof fn, "%s_profile.txt", prefix);
        FILE *fp = fopen(fn, "w");
        for (int j = 0; j < N; j++) fprintf(fp, "%.6e %.6e %.6e %.6e\n", zc(j), rho[j], p[j], 0.5 * (u[j] + u[j + 1]));
        fclose(fp);
    } else {
        fprintf(fs, "# R[m]  Pso[kPa]  ta[ms]  to[ms]  is[kPa.ms]  tpeak[ms]\n");
        for (int k = 0; k < np; k++) {
            Probe *P = &pb[k];
            double to = (P->state == 2) ? (P->tend - P->ta) : NAN;
            fprintf(fs, "%5.1f %10.4f %9.4f %8.4f %9.4f %9.4f\n", PR[k], P->peak / 1e3, P->ta * 1e3, to * 1e3,
                    P->imp * 1e-3 * 1e3 / (P->state == 2 ? 1.0 : 1.0), P->tpeak * 1e3);
        }
    }
    fclose(fs);
    if (mode == 3) {
        snprintf(fn, sizeof fn, "%s_det.txt", prefix);
        FILE *fd = fopen(fn, "w");
        fprintf(fd, "# programmed burn D %.1f p_CJ %.4e V_CJ %.5f Nc %d\n# j r_centre[m] t_light[s] t(p>=pCJ/2)[s] t(F=1)[s] pmax[Pa] (p+q)max[Pa]\n", DDET, PCJ, VCJ, Nc);
        for (int j = 0; j < Nc; j++)
            fprintf(fd, "%d %.6e %.6e %.6e %.6e %.6e %.6e\n", j, 0.5 * (r0init(j, rc, Nc) + r0init(j + 1, rc, Nc)), tlight[j],
                    det_t50[j], det_tF1[j], det_pmax[j], det_Pmax[j]);
        fclose(fd);
    }
    fprintf(stderr, "done: steps %ld cpu %.1f s dE/E0 %.3e\n", step, cpu, dE);
    return 0;
}
