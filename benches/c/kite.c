/*
 * kite.c: the straightforward C reference of the model `kiteloop run` integrates by default
 * (docs/MODEL.md; the paper's eqs. 1-15, Tables 1-3), for the speed comparison of issue 31
 * (scripts/bench-c.sh) and the cross-check of tests/c_reference.rs.
 *
 * Straightforward on purpose: classic RK4 at dt = 1 ms, each stage evaluating sin, cos,
 * log, tan and atan2 from libm afresh; plain loops over plain arrays; no shared
 * trigonometry, no fast paths. It computes the same outputs as `kiteloop run`: the seven
 * phase averages (traction, the pull at the ship forward / sideways / up, the quasi-steady
 * law, its glide ratio, the kite hanging still), the streaming rainflow count and DEL of
 * the traction, and the RMS tracking error.
 *
 *   gcc -O2 -o kite benches/c/kite.c -lm
 *   ./kite DIRECTION [OFFSET_DEG [DURATION_S [DISCARD_S]]]
 *
 * DIRECTION is `down` or `up`; OFFSET_DEG is path.offset_azimuth_deg (0 centred, 20 the
 * paper's off-centre case); DURATION_S and DISCARD_S default to Table 3's 1000 s and 200 s.
 * It prints `kiteloop run`'s headline numbers, then `key value` lines (full precision).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Tables 1-3 (src/sim/params.rs defaults). */
static const double M_KITE = 2.45, M_CABLES = 0.5, AREA = 5.0, SPAN = 3.0, VOLUME = 0.097;
static const double I_ZZ = 2.175, CL0 = 0.9856, GLA0 = 0.2041, K_GLA = 0.0422;
static const double K_L = -0.3718, C_BETA = 0.26, C_BETA_DOT = 0.014;
static const double R = 100.0, CABLE_CD = 0.4, CABLE_D = 0.004, H_A = 1.0;
static const double RHO = 1.23, W0 = 7.0, H0 = 40.0, HR = 0.1, DELTA = 0.0, V_S = 0.0;
static const double G = 9.81, DT = 0.001;
static const double KP = 3.0, KI = 0.1, KD = 1.1, TR = 0.4, ROLL_RATE_LIMIT = 0.4;
static const double THETA_C_DEG = 70.0, WIDTH_DEG = 40.0, HEIGHT_DEG = 15.0;
static const double WOHLER = 4.0;
enum { NB = 500, BINS = 100, MAX_PERIOD = 1 << 20, NSERIES = 7, MAX_RESIDUE = 4096 };

static double wrap(double a) { /* into (-pi, pi] */
  double w = fmod(a + M_PI, 2.0 * M_PI);
  if (w < 0.0) w += 2.0 * M_PI;
  w -= M_PI;
  return w <= -M_PI ? w + 2.0 * M_PI : w;
}

typedef struct { double x, y, z; } vec;
static vec v3(double x, double y, double z) { vec v = {x, y, z}; return v; }
static vec add(vec a, vec b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec sub(vec a, vec b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec scale(vec a, double k) { return v3(a.x * k, a.y * k, a.z * k); }
static double dot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static double norm(vec a) { return sqrt(dot(a, a)); }
static vec cross(vec a, vec b) {
  return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* State [theta, phi, theta', phi', yaw, yaw', roll]. */
typedef struct { double deriv[7], tension, cl, cd, wa_r; } eval_t;

static double wind_speed(double h) { /* eq. 8, 0 below the roughness length */
  return h <= HR ? 0.0 : W0 * log(h / HR) / log(H0 / HR);
}

/* Eqs. 1-11 at state s with the roll rate held (docs/MODEL.md, "Forces"). */
static eval_t eval(const double *s, double roll_rate) {
  double th = s[0], ph = s[1], thd = s[2], phd = s[3], psi = s[4], psid = s[5], roll = s[6];
  double st = sin(th), ct = cos(th), sp = sin(ph), cp = cos(ph);
  double m_i = M_KITE + M_CABLES / 3.0, m_g = M_KITE + M_CABLES / 2.0;
  double w = wind_speed(H_A + R * ct);
  double wx = w * cos(DELTA) - V_S, wy = w * sin(DELTA), wc = wx * cp + wy * sp; /* eq. 7 */
  vec wr = v3(st * wc, -wx * sp + wy * cp, -ct * wc);
  vec wa = sub(wr, v3(0.0, R * st * phd, -R * thd)); /* eq. 6 */
  double nwa = norm(wa);
  double x = sqrt(AREA / fmax(nwa, 1e-9)) * fabs(psid); /* eq. 5 as printed */
  double cl = CL0 + K_L * x, cd = cl * tan(GLA0 + K_GLA * x);
  /* e_t of Houska & Diehl's roll construction (eq. 4). */
  double sr = sin(roll), cr = cos(roll), nt = fmax(sqrt(wa.y * wa.y + wa.z * wa.z), 1e-12);
  double ex = wa.y / nt, ez = wa.z / nt;
  double se = fmin(fmax(wa.x * sr / nt / cr, -1.0), 1.0), ce = sqrt(1.0 - se * se);
  vec et = v3(sr, -cr * (se * ex + ce * ez), cr * (ce * ex - se * ez));
  double q = 0.5 * RHO * AREA * nwa;
  vec lift = scale(cross(wa, et), q * cl), drag = scale(wa, q * cd);                /* eq. 4 */
  vec line = scale(wa, CABLE_CD * RHO * (CABLE_D * R) / 8.0 * nwa);                  /* eq. 3 */
  vec grav = v3((VOLUME * RHO - m_g) * G * ct, 0.0, (VOLUME * RHO - m_g) * G * st); /* eq. 2 */
  vec f = add(add(lift, drag), add(line, grav));
  eval_t e;
  e.deriv[0] = thd;
  e.deriv[1] = phd;
  e.deriv[2] = -f.z / (m_i * R) + st * ct * phd * phd; /* eq. 1 */
  e.deriv[3] = (f.y / (m_i * R) - 2.0 * ct * phd * thd) / st;
  double beta = wrap(atan2(-wa.y, -wa.z) - psi); /* eqs. 9-11 */
  double k = 0.5 * RHO * AREA * SPAN / I_ZZ;
  e.deriv[4] = psid;
  e.deriv[5] = k * nwa * (nwa * C_BETA * beta - C_BETA_DOT * psid * SPAN * 0.5);
  e.deriv[6] = roll_rate;
  e.tension = f.x + m_i * R * (thd * thd + st * st * phd * phd);
  e.cl = cl;
  e.cd = cd;
  e.wa_r = wa.x;
  return e;
}

/* Streaming phase averager (docs/MODEL.md, "Numerics and statistics"). */
typedef struct {
  double sums[BINS], *cur, start, period_total;
  int n, recording, cycles;
} averager;

static void boundary(averager *a, double t, int record) {
  if (a->recording && record && a->n >= BINS) {
    for (int b = 0; b < BINS; b++) {
      int lo = b * a->n / BINS, hi = (b + 1) * a->n / BINS;
      double m = 0.0;
      for (int i = lo; i < hi; i++) m += a->cur[i];
      a->sums[b] += m / (hi - lo);
    }
    a->cycles++;
    a->period_total += t - a->start;
  }
  a->n = 0;
  a->recording = record;
  a->start = t;
}

static void push(averager *a, double v) {
  if (a->recording && a->n < MAX_PERIOD) a->cur[a->n++] = v;
}

static void curve_stats(const averager *a, double *mean, double *mx, double *mn) {
  *mean = 0.0, *mx = -INFINITY, *mn = INFINITY;
  for (int b = 0; b < BINS; b++) {
    double c = a->sums[b] / a->cycles;
    *mean += c;
    *mx = fmax(*mx, c);
    *mn = fmin(*mn, c);
  }
  *mean /= BINS;
}

/* Streaming rainflow (ASTM E1049-85 §5.4.4), as src/sim/fatigue.rs. */
typedef struct {
  long n;
  double x, d_last, last, res[MAX_RESIDUE], damage, counted;
  int k;
} rainflow;

static void rf_close(rainflow *r, double *res, int *k, double v, double *dmg, double *cnt) {
  res[(*k)++] = v;
  while (*k >= 3) {
    double x1 = res[*k - 3], x2 = res[*k - 2], x3 = res[*k - 1];
    if (fabs(x3 - x2) < fabs(x2 - x1)) break;
    double rng = fabs(x1 - x2);
    if (*k == 3) {
      *dmg += 0.5 * pow(rng, WOHLER), *cnt += 0.5;
      memmove(res, res + 1, 2 * sizeof(double));
      *k = 2;
    } else {
      *dmg += pow(rng, WOHLER), *cnt += 1.0;
      res[*k - 3] = x3;
      *k -= 2;
    }
  }
  (void)r;
}

static void rf_push(rainflow *r, double v) {
  if (r->n == 0) {
    r->x = v;
  } else if (r->n == 1) {
    r->d_last = v - r->x;
    rf_close(r, r->res, &r->k, r->x, &r->damage, &r->counted);
    r->x = v;
  } else if (v != r->x) {
    double d = v - r->x;
    if (r->d_last * d < 0.0) rf_close(r, r->res, &r->k, r->x, &r->damage, &r->counted);
    r->x = v;
    r->d_last = d;
  }
  r->last = v;
  r->n++;
}

/* The DEL if the signal ended now, over counted_s (1 Hz equivalent cycles). */
static double rf_del(const rainflow *r, double counted_s, double *cycles) {
  static double res[MAX_RESIDUE];
  int k = r->k;
  double dmg = r->damage, cnt = r->counted;
  memcpy(res, r->res, k * sizeof(double));
  if (r->n >= 3) rf_close(NULL, res, &k, r->last, &dmg, &cnt);
  for (int i = 0; i + 1 < k; i++) dmg += 0.5 * pow(fabs(res[i] - res[i + 1]), WOHLER), cnt += 0.5;
  *cycles = cnt;
  return dmg > 0.0 && counted_s > 0.0 ? pow(dmg / counted_s, 1.0 / WOHLER) : 0.0;
}

/* kN with 3 decimals, without the sign of a value that rounds to zero (as numbers::fixed). */
static const char *kn(double x, char *buf) {
  snprintf(buf, 32, "%.3f", x / 1e3);
  return strcmp(buf, "-0.000") ? buf : buf + 1;
}

int main(int argc, char **argv) {
  if (argc < 2 || (strcmp(argv[1], "down") && strcmp(argv[1], "up"))) {
    fprintf(stderr, "usage: %s down|up [OFFSET_DEG [DURATION_S [DISCARD_S]]]\n", argv[0]);
    return 2;
  }
  int down = !strcmp(argv[1], "down");
  double offset = argc > 2 ? atof(argv[2]) : 0.0;
  double duration = argc > 3 ? atof(argv[3]) : 1000.0;
  double discard = argc > 4 ? atof(argv[4]) : 200.0;
  double d2r = M_PI / 180.0;

  /* Target points (eq. 15) and the phase origin: the centre crossing heading towards the
   * offset side. */
  static vec pts[NB];
  static double pth[NB], pph[NB];
  for (int i = 0; i < NB; i++) {
    double t = 2.0 * M_PI * i / NB, s = sin(t), c = cos(t), den = 1.0 + s * s;
    pph[i] = offset * d2r + 0.5 * WIDTH_DEG * d2r * c / den;
    pth[i] = THETA_C_DEG * d2r + 0.5 * HEIGHT_DEG * d2r * s * c / (0.3534 * den);
    pts[i] = v3(R * sin(pth[i]) * cos(pph[i]), R * sin(pth[i]) * sin(pph[i]),
                R * cos(pth[i]) + H_A);
  }
  int step = down ? 1 : -1;
  int origin = (down == (offset >= 0.0)) ? 3 * NB / 4 : NB / 4;

  /* Initial state: at the origin, along the path at Loyd's speed, facing the wind. */
  double s[7] = {pth[origin], pph[origin], 0, 0, 0, 0, 0};
  double v0 = fmax(eval(s, 0.0).wa_r, 0.0) / tan(GLA0);
  int nx = (origin + step + NB) % NB;
  double dth = pth[nx] - s[0], dph = (pph[nx] - s[1]) * sin(s[0]);
  double nrm = fmax(sqrt(dth * dth + dph * dph), 1e-12);
  s[2] = v0 * dth / nrm / R;
  s[3] = v0 * dph / nrm / (R * sin(s[0]));
  {
    /* The apparent wind's heading at the start (eq. 9's chi_a): rebuild w_a. */
    double st = sin(s[0]), ct = cos(s[0]), sp = sin(s[1]), cp = cos(s[1]);
    double w = wind_speed(H_A + R * ct), wx = w * cos(DELTA) - V_S, wy = w * sin(DELTA);
    double wc = wx * cp + wy * sp;
    vec wa = sub(v3(st * wc, -wx * sp + wy * cp, -ct * wc), v3(0, R * st * s[3], -R * s[2]));
    s[4] = atan2(-wa.y, -wa.z);
  }

  averager av[NSERIES];
  memset(av, 0, sizeof av);
  for (int i = 0; i < NSERIES; i++) av[i].cur = malloc(MAX_PERIOD * sizeof(double));
  static rainflow rf;
  int rf_on = 0, target = origin, nearest = origin, have_prev = 0;
  double rf_from = 0.0, del = 0.0, rf_cycles = 0.0;
  double integral = 0.0, prev = 0.0, err_sq = 0.0, t = 0.0;
  long progress = 0, next_boundary = 0, err_n = 0, steps = (long)llround(duration / DT), k;
  double line_cd = CABLE_CD * CABLE_D * R / (4.0 * AREA);
  const char *crash = NULL;

  for (k = 0; k < steps; k++) {
    double st = sin(s[0]), ct = cos(s[0]), sp = sin(s[1]), cp = cos(s[1]);
    vec er = v3(st * cp, st * sp, ct), ep = v3(-sp, cp, 0.0), eth = v3(-ct * cp, -ct * sp, st);
    vec p = add(scale(er, R), v3(0, 0, H_A));
    vec v = sub(scale(ep, R * st * s[3]), scale(eth, R * s[2]));

    /* Controller (eqs. 12-14): validate targets within R_v = |v| TR, then the PID. */
    double rv = norm(v) * TR;
    for (int a = 0; a < NB && dot(sub(pts[target], p), sub(pts[target], p)) < rv * rv; a++)
      target = (target + step + NB) % NB;
    vec d = sub(pts[target], p);
    double gamma = atan2(dot(v, ep), dot(v, eth)), gamma_ref = atan2(dot(d, ep), dot(d, eth));
    double xi = wrap(gamma_ref - gamma);
    integral += xi * DT;
    double xi_dot = have_prev ? wrap(xi - prev) / DT : 0.0;
    prev = xi, have_prev = 1;
    double roll_rate = fmin(fmax(-(KP * xi + KI * integral + KD * xi_dot), -ROLL_RATE_LIMIT),
                            ROLL_RATE_LIMIT);

    /* The path point nearest the kite, followed along the path; a period starts when it
     * passes the phase origin. */
    for (;;) {
      int a = (nearest + 1) % NB, b = (nearest + NB - 1) % NB;
      double dn = dot(sub(pts[nearest], p), sub(pts[nearest], p));
      double da = dot(sub(pts[a], p), sub(pts[a], p)), db = dot(sub(pts[b], p), sub(pts[b], p));
      if (da < dn && da <= db) nearest = a, progress += step;
      else if (db < dn) nearest = b, progress -= step;
      else break;
    }
    double tracking = norm(sub(pts[nearest], p));
    int record = t >= discard;
    if (progress >= next_boundary) {
      next_boundary += NB;
      int before = av[0].cycles;
      for (int i = 0; i < NSERIES; i++) boundary(&av[i], t, record);
      if (record && !rf_on) rf_on = 1, rf_from = t;
      else if (record && av[0].cycles > before) del = rf_del(&rf, t - rf_from, &rf_cycles);
    }
    if (record) err_sq += tracking * tracking, err_n++;

    /* Classic RK4 with the roll rate held over the step. */
    double k1[7], k2[7], k3[7], k4[7], x[7];
    eval_t e = eval(s, roll_rate);
    memcpy(k1, e.deriv, sizeof k1);
    for (int i = 0; i < 7; i++) x[i] = s[i] + 0.5 * DT * k1[i];
    memcpy(k2, eval(x, roll_rate).deriv, sizeof k2);
    for (int i = 0; i < 7; i++) x[i] = s[i] + 0.5 * DT * k2[i];
    memcpy(k3, eval(x, roll_rate).deriv, sizeof k3);
    for (int i = 0; i < 7; i++) x[i] = s[i] + DT * k3[i];
    memcpy(k4, eval(x, roll_rate).deriv, sizeof k4);
    for (int i = 0; i < 7; i++) s[i] += DT / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);

    /* The step start's outputs into the averagers. */
    double law = 0.0, cde = e.cd + line_cd, glide = e.cl / cde;
    if (e.wa_r > 0.0)
      law = 0.5 * RHO * AREA * sqrt(e.cl * e.cl + cde * cde) * e.wa_r * e.wa_r * (1 + glide * glide);
    double series[NSERIES] = {e.tension,      e.tension * er.x, e.tension * er.y, e.tension * er.z,
                              law,            glide,            law / (1.0 + glide * glide)};
    for (int i = 0; i < NSERIES; i++) push(&av[i], series[i]);
    if (rf_on) rf_push(&rf, e.tension);

    t = (k + 1) * DT;
    int finite = 1;
    for (int i = 0; i < 7; i++) finite &= isfinite(s[i]);
    if (!finite || e.cd <= 0.0 || s[0] >= M_PI / 2.0 || s[0] <= 0.0 || !isfinite(e.tension)) {
      crash = !finite ? "non-finite state" : e.cd <= 0.0 ? "coefficients out of range"
              : s[0] <= 0.0 ? "over the zenith" : "left the hemisphere";
      k++;
      break;
    }
  }

  printf("model seed, %s-loops, %.0f s simulated in %ld steps\n", argv[1], t, k);
  if (av[0].cycles == 0) {
    printf("no complete loop after the discarded start: no phase average\n");
  } else {
    double m[NSERIES], mx[NSERIES], mn[NSERIES];
    for (int i = 0; i < NSERIES; i++) curve_stats(&av[i], &m[i], &mx[i], &mn[i]);
    double period = av[0].period_total / av[0].cycles;
    printf("phase-averaged traction over %d loops (period %.2f s):\n", av[0].cycles, period);
    printf("  mean %.1f N  max %.1f N  min %.1f N  amplitude %.1f N (%.2f %%)\n", m[0], mx[0],
           mn[0], mx[0] - mn[0], (mx[0] - mn[0]) / m[0] * 100.0);
    printf("  line fatigue: damage-equivalent load %.1f N over %.1f rainflow cycles\n", del,
           rf_cycles);
    char b[6][32];
    printf("  pull at the ship: forward %s kN (min %s, max %s)  sideways to port %s kN"
           "  upward %s kN\n", kn(m[1], b[0]), kn(mn[1], b[1]), kn(mx[1], b[2]), kn(m[2], b[3]),
           kn(m[3], b[4]));
    printf("  heeling moment %s kN·m\n", kn(m[2] * H_A, b[5]));
    printf("  thrust power 0 W (the ship does not move: ship.speed_m_s = 0)\n");
    printf("  quasi-steady crosswind law: mean %s kN; simulated / law = %.4f\n", kn(m[4], b[0]),
           m[0] / m[4]);
    printf("  its glide ratio C_L/C_D %.2f (%.2f to %.2f round the loop); a kite hanging still"
           " %.1f N, %.1f times less\n", m[5], mn[5], mx[5], m[6], m[4] / m[6]);
    printf("mean_traction_n %.17g\nmax_traction_n %.17g\nmin_traction_n %.17g\n", m[0], mx[0],
           mn[0]);
    printf("period_s %.17g\ncycles %d\ndel_n %.17g\nforward_mean_n %.17g\nup_mean_n %.17g\n",
           period, av[0].cycles, del, m[1], m[3]);
    printf("theory_mean_n %.17g\n", m[4]);
  }
  if (err_n > 0) printf("  tracking: %.2f m RMS from the target figure\n", sqrt(err_sq / err_n));
  if (crash) printf("CRASHED at %.3f s: %s\n", t, crash);
  return 0;
}
