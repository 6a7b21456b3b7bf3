/* recip-prony -- a Prony series for a recip deck, fitted to measured
 * dynamic moduli (doc/prony.md).
 *
 *   recip-prony --hz|--rad [options] TABLE
 *
 * TABLE: columns of frequency, E' and E'' (or tan delta), and with --tref
 * a temperature; '#' lines, blank lines and lines that do not start with a
 * number (a CSV header) are skipped; blanks, tabs, commas or semicolons
 * separate the columns.  The arms' times are spaced evenly on a log scale
 * over the (reduced) frequencies' range, 1/w_max to 1/w_min; their moduli
 * and E0 are the non-negative least-squares fit of the relative residuals
 * of E' and E'' (prony.h).  Writes MATERIAL and PRONY cards (or, with
 * --si, SOLID and ARM in Pa and s) on stdout, the fit's residual in
 * comment lines; --plot PREFIX adds PREFIX.dat, PREFIX.gp and the picture.
 * Exit status: 0 fitted, 2 bad usage or table, 3 the fit failed (no
 * relaxed modulus, LAPACK).
 */
#include "prony.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXCOL 64

typedef struct {
    const char *table;           /* the input */
    int hz;                      /* 1 Hz, 0 rad/s, -1 not said */
    int tan;                     /* the third column is tan delta */
    int shear;                   /* G', G'': E = 2 (1 + nu) G */
    double nu, scale;
    int col[4];                  /* 0-based: frequency, E', E'' (tan), T */
    int temp;                    /* --tref given: a temperature column */
    double tref;
    int shift;                   /* 0 none, 1 WLF, 2 Arrhenius */
    double c1, c2, ea;
    double fmin, fmax;           /* --range, in the frequency's unit; 0: all */
    double extend;               /* --extend: decades of arm times past the data's */
    int narm;                    /* -n; 0: from tol */
    double tol;
    int si;                      /* SOLID + ARM instead of MATERIAL + PRONY */
    const char *out, *arms, *plot, *term;
} opts;

typedef struct {
    int m;
    double *w, *e1, *e2, *t, *la; /* rad/s (reduced), Pa, Pa, temperature, log10 aT */
    int *line;
} table;

static void usage(FILE *f)
{
    fprintf(f,
        "usage: recip-prony --hz|--rad [options] TABLE\n"
        "  a Prony series for a recip deck from measured E', E'' (doc/prony.md)\n"
        "  TABLE              columns: frequency, E', E'' [, temperature]\n"
        "  --hz, --rad        the frequency is in Hz, or in rad/s (one is required)\n"
        "  --tan              the third column is tan delta, not E''\n"
        "  --shear            the moduli are shear moduli G', G'' (E = 2 (1 + nu) G)\n"
        "  --scale S          multiply the moduli by S to make them Pa (MPa: --scale 1e6)\n"
        "  --nu NU            Poisson's ratio of the cards (default 0.49)\n"
        "  --cols F,E1,E2[,T] the table's columns to read, from 1 (default 1,2,3,4)\n"
        "  --tref T           shift to a master curve at T (deg C; the 4th column: deg C)\n"
        "  --wlf C1 C2        ... by WLF: log10 aT = -C1 (T - Tref)/(C2 + T - Tref)\n"
        "  --arrhenius EA     ... by Arrhenius: log10 aT = EA/(R ln 10) (1/T - 1/Tref), J/mol\n"
        "  --range FMIN FMAX  fit the points of (reduced) frequency within [FMIN, FMAX]\n"
        "  --extend D         space the arms' times over D decades more on either side\n"
        "                     of the data's 1/w_max .. 1/w_min (default 0)\n"
        "  -n N               N arms (1-64)\n"
        "  --tol TOL          the fewest arms (at most 2 a decade of the times) whose rms\n"
        "                     relative residual is <= TOL (default without -n: 0.02)\n"
        "  --si               SOLID and ARM cards (Pa, s) instead of MATERIAL and PRONY\n"
        "  -o FILE            the cards into FILE (default stdout)\n"
        "  --arms FILE        E0 and the arms to full precision: rows 'k tau_k/s E_k/Pa'\n"
        "  --plot PREFIX      PREFIX.dat, PREFIX.gp and, with gnuplot, PREFIX.png\n"
        "  --term png|pdf|svg the picture's format (pngcairo, pdfcairo, svg)\n"
        "exit status: 0 fitted, 2 bad usage or table, 3 the fit failed\n");
}

static int die(const char *fmt, const char *a)
{
    fprintf(stderr, "recip-prony: ");
    fprintf(stderr, fmt, a);
    fputc('\n', stderr);
    return 2;
}

/* s as a number into *x: 1, or 0 when it is not one whole. */
static int number(const char *s, double *x)
{
    char *end;
    if (!s || !*s) return 0;
    errno = 0;
    *x = strtod(s, &end);
    return *end == '\0' && errno == 0 && isfinite(*x);
}

static int parse_cols(const char *s, opts *o)
{
    int n = 0;
    const char *p = s;
    while (*p && n < 4) {
        char *end;
        long v = strtol(p, &end, 10);
        if (end == p || v < 1 || v > MAXCOL) return 0;
        o->col[n++] = (int)v - 1;
        p = *end == ',' ? end + 1 : end;
        if (*end && *end != ',') return 0;
    }
    return n >= 3 && !*p;
}

/* The options into o: 0, or the exit status of a usage error. */
static int parse(int argc, char **argv, opts *o)
{
    int i;
    memset(o, 0, sizeof *o);
    o->hz = -1;
    o->nu = 0.49;
    o->scale = 1;
    o->col[0] = 0; o->col[1] = 1; o->col[2] = 2; o->col[3] = 3;
    o->term = "png";
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = argc - i - 1;
#define NEED(k) do { if (more < (k)) return die("%s needs a value (--help)", a); } while (0)
#define NUM(dst) do { NEED(1); if (!number(argv[++i], &(dst))) return die("%s: not a number", a); } while (0)
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(stdout); exit(0); }
        else if (!strcmp(a, "--hz")) o->hz = 1;
        else if (!strcmp(a, "--rad")) o->hz = 0;
        else if (!strcmp(a, "--tan")) o->tan = 1;
        else if (!strcmp(a, "--shear")) o->shear = 1;
        else if (!strcmp(a, "--si")) o->si = 1;
        else if (!strcmp(a, "--scale")) NUM(o->scale);
        else if (!strcmp(a, "--nu")) NUM(o->nu);
        else if (!strcmp(a, "--tref")) { NUM(o->tref); o->temp = 1; }
        else if (!strcmp(a, "--wlf")) { NEED(2); o->shift = 1;
            if (!number(argv[i + 1], &o->c1) || !number(argv[i + 2], &o->c2))
                return die("%s: two numbers, C1 and C2", a);
            i += 2; }
        else if (!strcmp(a, "--arrhenius")) { NUM(o->ea); o->shift = 2; }
        else if (!strcmp(a, "--range")) { NEED(2);
            if (!number(argv[i + 1], &o->fmin) || !number(argv[i + 2], &o->fmax) ||
                !(o->fmin > 0) || !(o->fmax > o->fmin))
                return die("%s: two numbers 0 < FMIN < FMAX", a);
            i += 2; }
        else if (!strcmp(a, "--extend")) { NUM(o->extend);
            if (!(o->extend >= 0) || o->extend > 10) return die("--extend: 0 to 10 decades", ""); }
        else if (!strcmp(a, "-n")) { double x; NUM(x);
            if (x != floor(x) || x < 1 || x > PRONY_MAXARM) return die("-n: an integer 1 to 64, not %s", argv[i]);
            o->narm = (int)x; }
        else if (!strcmp(a, "--tol")) { NUM(o->tol); if (!(o->tol > 0)) return die("--tol: a number > 0", ""); }
        else if (!strcmp(a, "--cols")) { NEED(1); if (!parse_cols(argv[++i], o))
            return die("--cols: three or four column numbers from 1, as 1,2,3 (not %s)", argv[i]); }
        else if (!strcmp(a, "-o")) { NEED(1); o->out = argv[++i]; }
        else if (!strcmp(a, "--arms")) { NEED(1); o->arms = argv[++i]; }
        else if (!strcmp(a, "--plot")) { NEED(1); o->plot = argv[++i]; }
        else if (!strcmp(a, "--term")) { NEED(1); o->term = argv[++i];
            if (strcmp(o->term, "png") && strcmp(o->term, "pdf") && strcmp(o->term, "svg"))
                return die("--term: png, pdf or svg, not %s", o->term); }
        else if (a[0] == '-' && a[1]) return die("unknown option %s (--help)", a);
        else if (o->table) return die("one table only (%s is a second)", a);
        else o->table = a;
#undef NUM
#undef NEED
    }
    if (!o->table) { usage(stderr); return 2; }
    if (o->hz < 0)
        return die("say the frequency's unit: --hz or --rad (%s)", o->table);
    if (!(o->nu > -1 && o->nu < 0.5)) return die("--nu: -1 < NU < 0.5", "");
    if (!(o->scale > 0)) return die("--scale: a number > 0", "");
    if (o->temp != (o->shift != 0))
        return die("%s", o->temp ? "--tref needs --wlf C1 C2 or --arrhenius EA"
                                 : "--wlf and --arrhenius need --tref T");
    if (o->narm && o->tol > 0) return die("-n or --tol, not both", "");
    if (!o->narm && !(o->tol > 0)) o->tol = 0.02;
    return 0;
}

/* Split line into at most MAXCOL fields (blanks, tabs, commas, semicolons). */
static int split(char *line, char *f[MAXCOL])
{
    int n = 0;
    char *p = line;
    for (;;) {
        while (*p == ' ' || *p == '\t' || *p == ',' || *p == ';' || *p == '\r' || *p == '\n') p++;
        if (!*p || n == MAXCOL) return n;
        f[n++] = p;
        while (*p && !strchr(" \t,;\r\n", *p)) p++;
        if (*p) *p++ = '\0';
    }
}

static void table_free(table *t)
{
    free(t->w); free(t->e1); free(t->e2); free(t->t); free(t->la); free(t->line);
}

/* The table into t, converted (rad/s, Pa, E''), shifted and cut to the
 * range: 0, or an exit status after a message. */
static int read_table(const opts *o, table *t)
{
    FILE *f = fopen(o->table, "r");
    char buf[4096], *fld[MAXCOL];
    int cap = 0, lineno = 0, need = o->temp ? 4 : 3, skipped = 0, cut = 0, k;
    double x[4];
    memset(t, 0, sizeof *t);
    if (!f) { fprintf(stderr, "recip-prony: %s: %s\n", o->table, strerror(errno)); return 2; }
    while (fgets(buf, sizeof buf, f)) {
        int n, bad = 0;
        double e1, e2, w, la = 0, fr;
        lineno++;
        n = split(buf, fld);
        if (n == 0 || fld[0][0] == '#') continue;
        if (!number(fld[0], &x[0])) { skipped++; continue; }  /* a header */
        for (k = 0; k < need; k++)
            if (o->col[k] >= n || !number(fld[o->col[k]], &x[k])) bad = 1;
        if (bad) {
            char cols[64];
            snprintf(cols, sizeof cols, "%d,%d,%d", o->col[0] + 1, o->col[1] + 1, o->col[2] + 1);
            if (o->temp)
                snprintf(cols + strlen(cols), sizeof cols - strlen(cols), ",%d", o->col[3] + 1);
            fprintf(stderr, "recip-prony: %s:%d: expected %d numbers in columns %s%s\n",
                    o->table, lineno, need, cols, o->temp ? " (the 4th: the temperature, --tref)" : "");
            fclose(f);
            return 2;
        }
        fr = x[0];
        w = o->hz ? 2 * M_PI * fr : fr;
        e1 = x[1] * o->scale;
        e2 = o->tan ? e1 * x[2] : x[2] * o->scale;
        if (o->shear) { e1 *= 2 * (1 + o->nu); e2 *= 2 * (1 + o->nu); }
        if (!(w > 0) || !(e1 > 0) || !(e2 > 0)) {
            fprintf(stderr, "recip-prony: %s:%d: frequency %g, E' %g, E'' %g: expected all > 0 "
                    "(a relative fit needs them)\n", o->table, lineno, fr, e1, e2);
            fclose(f);
            return 2;
        }
        if (o->temp) {
            la = o->shift == 1 ? prony_wlf(x[3], o->tref, o->c1, o->c2)
                               : prony_arrhenius(x[3], o->tref, o->ea);
            if (!isfinite(la)) {
                fprintf(stderr, "recip-prony: %s:%d: temperature %g: WLF undefined (C2 + T - "
                        "Tref <= 0)\n", o->table, lineno, x[3]);
                fclose(f);
                return 2;
            }
            w *= pow(10, la);
        }
        fr = o->hz ? w / (2 * M_PI) : w;     /* reduced, in the input's unit */
        if (o->fmax > 0 && (fr < o->fmin || fr > o->fmax)) { cut++; continue; }
        if (t->m == cap) {
            cap = cap ? 2 * cap : 256;
            if (!(t->w = realloc(t->w, (size_t)cap * sizeof *t->w)) ||
                !(t->e1 = realloc(t->e1, (size_t)cap * sizeof *t->e1)) ||
                !(t->e2 = realloc(t->e2, (size_t)cap * sizeof *t->e2)) ||
                !(t->t = realloc(t->t, (size_t)cap * sizeof *t->t)) ||
                !(t->la = realloc(t->la, (size_t)cap * sizeof *t->la)) ||
                !(t->line = realloc(t->line, (size_t)cap * sizeof *t->line))) {
                fclose(f);
                fprintf(stderr, "recip-prony: out of memory\n");
                return 3;
            }
        }
        t->w[t->m] = w;
        t->e1[t->m] = e1;
        t->e2[t->m] = e2;
        t->t[t->m] = o->temp ? x[3] : NAN;
        t->la[t->m] = la;
        t->line[t->m] = lineno;
        t->m++;
    }
    fclose(f);
    if (skipped)
        fprintf(stderr, "recip-prony: %s: %d line%s not starting with a number skipped (a header)\n",
                o->table, skipped, skipped == 1 ? "" : "s");
    if (cut)
        fprintf(stderr, "recip-prony: %s: %d point%s outside --range left out\n", o->table, cut,
                cut == 1 ? "" : "s");
    if (t->m < 2) {
        fprintf(stderr, "recip-prony: %s: %d point%s to fit, expected at least 2\n", o->table,
                t->m, t->m == 1 ? "" : "s");
        return 2;
    }
    return 0;
}

/* x as a deck field of at most 9 characters, as precise as fits. */
static void field(double x, char *out)
{
    int p;
    for (p = 9; p >= 1; p--) {
        char e[32], *m;
        snprintf(out, 32, "%.*G", p, x);
        /* 1.2E-05 -> 1.2E-5; 0.5 -> .5 */
        if ((m = strchr(out, 'E')) != NULL) {
            char *q = m + 1, sign = 0;
            if (*q == '+' || *q == '-') sign = *q++;
            while (*q == '0' && q[1]) q++;
            snprintf(e, sizeof e, "E%s%s", sign == '-' ? "-" : "", q);
            strcpy(m, e);
        }
        if (!strncmp(out, "0.", 2)) memmove(out, out + 1, strlen(out));
        else if (!strncmp(out, "-0.", 3)) memmove(out + 1, out + 2, strlen(out + 1));
        if (strlen(out) <= 9) return;
    }
}

static void card2(FILE *f, const char *kw, double a, double b)
{
    char x[32], y[32];
    field(a, x);
    field(b, y);
    fprintf(f, "%-10s%10s%10s\n", kw, x, y);
}

/* The series with its zero arms dropped, longest first. */
static void drop_zeros(prony_series *s)
{
    int k, n = 0;
    for (k = 0; k < s->n; k++)
        if (s->e[k] > 0) {
            s->e[n] = s->e[k];
            s->tau[n] = s->tau[k];
            n++;
        }
    s->n = n;
}

/* The cards (and their comments) of the fitted s onto f. */
static void write_cards(FILE *f, const opts *o, const table *t, const prony_series *s,
                        int narm, const prony_resid *r)
{
    double einf = s->e0, wmin = t->w[0], wmax = t->w[0], tau = s->tau[0], sum = 0;
    const double u = o->hz ? 2 * M_PI : 1;
    const char *fu = o->hz ? "Hz" : "rad/s";
    char a[32], b[32];
    int k, i;
    for (k = 0; k < s->n; k++) { einf += s->e[k]; sum += s->e[k]; }
    for (i = 0; i < t->m; i++) { wmin = fmin(wmin, t->w[i]); wmax = fmax(wmax, t->w[i]); }
    fprintf(f, "$ recip-prony: %d arm%s (%d of %d with a modulus > 0) fitted to the %d points of %s,\n",
            s->n, s->n == 1 ? "" : "s", s->n, narm, t->m, o->table);
    fprintf(f, "$   %s %g to %g %s%s", o->temp ? "reduced frequency" : "frequency",
            wmin / u, wmax / u, fu, o->temp ? "" : "\n");
    if (o->temp)
        fprintf(f, " at Tref = %g C (%s)\n", o->tref, o->shift == 1 ? "WLF" : "Arrhenius");
    if (o->extend > 0)
        fprintf(f, "$   arms' times spaced over %g decades past the data's on either side\n", o->extend);
    fprintf(f, "$ relative residual: rms %.3g%% (E' %.3g%%, E'' %.3g%%), largest %.3g%%\n",
            100 * r->rms, 100 * r->rms1, 100 * r->rms2, 100 * r->max);
    fprintf(f, "$ E0 = %.6G Pa, Einf = %.6G Pa, E0/Einf = %.6G; nu = %g (given, not fitted)\n",
            s->e0, einf, s->e0 / einf, o->nu);
    if (o->si) {
        /* EINF blank: E0 plus the arms (as printed, so that they agree) */
        fprintf(f, "$ SOLID TAU blank: the time unit is the longest arm's, %.6G s\n", tau);
        fprintf(f, "$KEYWORD |  field 1|  field 2|  field 3|  field 4|\n");
        field(s->e0, a);
        field(o->nu, b);
        fprintf(f, "%-10s%10s%10s%10s\n", "SOLID", a, "", b);
        for (k = 0; k < s->n; k++) card2(f, "ARM", s->e[k], s->tau[k]);
        return;
    }
    fprintf(f, "$ tau = %.6G s, the longest arm's: V_HAT = V tau/eps (SOLID TAU, or the time unit)\n", tau);
    fprintf(f, "$KEYWORD |  field 1|  field 2|\n");
    card2(f, "MATERIAL", s->e0 / einf, o->nu);
    for (k = 0; k < s->n; k++) card2(f, "PRONY", s->e[k] / sum, s->tau[k] / tau);
}

/* PREFIX.dat (the points and a smooth fit), PREFIX.gp, and the picture
 * when gnuplot runs: 0 or an exit status. */
static int write_plot(const opts *o, const table *t, const prony_series *s, const prony_resid *r)
{
    char path[4200], pic[4200];
    const double u = o->hz ? 2 * M_PI : 1;
    const char *fu = o->hz ? "Hz" : "rad/s";
    double wmin = t->w[0], wmax = t->w[0];
    FILE *f;
    int i;
    for (i = 0; i < t->m; i++) { wmin = fmin(wmin, t->w[i]); wmax = fmax(wmax, t->w[i]); }
    snprintf(path, sizeof path, "%s.dat", o->plot);
    if (!strcmp(path, o->table)) {
        fprintf(stderr, "recip-prony: --plot %s would overwrite the table %s: another PREFIX\n",
                o->plot, o->table);
        return 2;
    }
    if (!(f = fopen(path, "w"))) { fprintf(stderr, "recip-prony: %s: %s\n", path, strerror(errno)); return 2; }
    fprintf(f, "# recip-prony %s: the points of %s against the fit (%d arms)\n", path, o->table, s->n);
    fprintf(f, "# block 0, one row a point: f (%s%s), E' and E'' measured, fitted (Pa), "
            "their relative residuals (%%), log10 aT, T\n", fu, o->temp ? ", reduced" : "");
    fprintf(f, "# f E1 E2 E1fit E2fit res1 res2 log10aT T\n");
    for (i = 0; i < t->m; i++) {
        double f1, f2;
        prony_moduli(s, t->w[i], &f1, &f2);
        fprintf(f, "%.9e %.9e %.9e %.9e %.9e %.6e %.6e %.6g %.6g\n", t->w[i] / u, t->e1[i], t->e2[i],
                f1, f2, 100 * (f1 - t->e1[i]) / t->e1[i], 100 * (f2 - t->e2[i]) / t->e2[i], t->la[i], t->t[i]);
    }
    fprintf(f, "\n\n# block 1: the fit, from half the lowest frequency to twice the highest\n# f E1fit E2fit tan_delta\n");
    for (i = 0; i <= 400; i++) {
        double w = wmin / 2 * pow(4 * wmax / wmin, i / 400.0), f1, f2;
        prony_moduli(s, w, &f1, &f2);
        fprintf(f, "%.9e %.9e %.9e %.9e\n", w / u, f1, f2, f2 / f1);
    }
    fclose(f);
    snprintf(pic, sizeof pic, "%s.%s", o->plot, o->term);
    snprintf(path, sizeof path, "%s.gp", o->plot);
    if (!(f = fopen(path, "w"))) { fprintf(stderr, "recip-prony: %s: %s\n", path, strerror(errno)); return 2; }
    fprintf(f, "# recip-prony: %s.dat drawn (gnuplot %s)\n", o->plot, path);
    if (!strcmp(o->term, "pdf"))
        fprintf(f, "set terminal pdfcairo size 6in,5in enhanced font ',10'\n");
    else if (!strcmp(o->term, "svg"))
        fprintf(f, "set terminal svg size 900,720 enhanced font ',12' background '#ffffff'\n");
    else
        fprintf(f, "set terminal pngcairo size 900,720 enhanced font ',11'\n");
    fprintf(f, "set output '%s'\nd = '%s.dat'\n", pic, o->plot);
    /* both panels on one x range, the keys in the right margin (never on
     * the points) */
    fprintf(f, "set multiplot layout 2,1 margins 0.12, 0.76, 0.1, 0.9 spacing 0, 0.03\n");
    fprintf(f, "set label 1 \"%s: %d arm%s, rms relative residual %.2g%%\" at screen 0.44, screen 0.955 center noenhanced\n",
            o->table, s->n, s->n == 1 ? "" : "s", 100 * r->rms);
    fprintf(f, "set logscale xy\nset xrange [%.9g:%.9g]\nset format x ''\nset format y '10^{%%T}'\n"
            "set grid lc rgb '#dddddd'\n", wmin / u / 2, 2 * wmax / u);
    fprintf(f, "set ylabel \"{/:Italic E}', {/:Italic E}'' (Pa)\"\n");
    fprintf(f, "set key at screen 0.78, graph 1 left top box samplen 2\n");
    fprintf(f, "plot d index 0 using 1:2 with points pt 7 ps 0.7 lc 1 title \"{/:Italic E}' measured\", \\\n"
               "     d index 0 using 1:3 with points pt 6 ps 0.7 lc 2 title \"{/:Italic E}'' measured\", \\\n"
               "     d index 1 using 1:2 with lines lw 2 lc 1 title \"{/:Italic E}' fit\", \\\n"
               "     d index 1 using 1:3 with lines lw 2 dt 2 lc 2 title \"{/:Italic E}'' fit\"\n");
    fprintf(f, "unset label 1\nset size ratio 0\nunset logscale y\nset format y '%%g'\nset format x '10^{%%T}'\n");
    fprintf(f, "set xlabel \"%s {/:Italic f} (%s)%s\"\n", o->temp ? "reduced frequency" : "frequency",
            fu, o->temp ? " at the reference temperature" : "");
    fprintf(f, "set ylabel 'relative residual (%%)'\nset key at screen 0.78, graph 1 left top box samplen 2\n");
    fprintf(f, "set xzeroaxis lt -1\n");
    fprintf(f, "plot d index 0 using 1:6 with points pt 7 ps 0.6 lc 1 title \"{/:Italic E}'\", \\\n"
               "     d index 0 using 1:7 with points pt 6 ps 0.6 lc 2 title \"{/:Italic E}''\"\n");
    fprintf(f, "unset multiplot\n");
    fclose(f);
    /* the picture, when gnuplot is there (its absence is not an error) */
    if (system("command -v gnuplot >/dev/null 2>&1") == 0) {
        char cmd[8500];
        snprintf(cmd, sizeof cmd, "gnuplot '%s'", path);
        if (strchr(path, '\'') || system(cmd) != 0) {
            fprintf(stderr, "recip-prony: gnuplot %s failed\n", path);
            return 3;
        }
        fprintf(stderr, "recip-prony: %s (the points against the fit)\n", pic);
    } else
        fprintf(stderr, "recip-prony: no gnuplot: %s and %s.dat written, no picture\n", path, o->plot);
    return 0;
}

int main(int argc, char **argv)
{
    opts o;
    table t;
    prony_series s, best;
    prony_resid r, rbest;
    double tau[PRONY_MAXARM], wmin, wmax;
    int rc, n, nlo, nhi, i, nbest = 0;
    FILE *out = stdout;
    if ((rc = parse(argc, argv, &o)) != 0) return rc;
    if ((rc = read_table(&o, &t)) != 0) { table_free(&t); return rc; }
    wmin = wmax = t.w[0];
    for (i = 0; i < t.m; i++) { wmin = fmin(wmin, t.w[i]); wmax = fmax(wmax, t.w[i]); }
    wmin /= pow(10, o.extend);   /* the arms' times: 1/wmax .. 1/wmin */
    wmax *= pow(10, o.extend);
    nlo = o.narm ? o.narm : 1;
    /* by tolerance: at most 2 arms a decade (closer times are not told
     * apart by the data: the fit only trades moduli between them) */
    nhi = o.narm ? o.narm : (int)fmin(PRONY_MAXARM, fmax(1, floor(2 * log10(wmax / wmin)) + 1));
    if (2 * t.m < nlo + 1) {
        fprintf(stderr, "recip-prony: %d points cannot fix %d arms and E0\n", t.m, nlo);
        table_free(&t);
        return 2;
    }
    if (nhi + 1 > 2 * t.m) nhi = 2 * t.m - 1;
    rbest.rms = INFINITY;
    for (n = nlo; n <= nhi; n++) {
        prony_times(n, wmin, wmax, tau);
        rc = prony_fit(t.m, t.w, t.e1, t.e2, n, tau, &s, &r);
        if (rc) {
            fprintf(stderr, "recip-prony: the fit of %d arms failed (%s %d)\n", n,
                    rc == -1 ? "out of memory" : rc == -2 ? "no convergence" : "LAPACK dgels info", rc);
            table_free(&t);
            return 3;
        }
        if (r.rms < rbest.rms) { best = s; rbest = r; nbest = n; }
        if (!o.narm && r.rms <= o.tol) break;
    }
    if (!o.narm && rbest.rms > o.tol)
        fprintf(stderr, "recip-prony: warning: no fit within --tol %g of at most %d arms (2 a "
                "decade): the best, %d arms, has an rms relative residual of %.3g (noise, or "
                "data the model does not follow; --extend widens the arms' times)\n",
                o.tol, nhi, nbest, rbest.rms);
    if (!o.narm) { s = best; r = rbest; n = nbest; } else n = o.narm;
    drop_zeros(&s);
    if (!(s.e0 > 0) || s.n == 0) {
        fprintf(stderr, "recip-prony: the fit gives %s: no relaxed (rubbery) plateau within the "
                "data, or no dispersion; a recip material needs both (narrow --range, or measure "
                "to lower frequencies)\n", s.n == 0 ? "no arm of modulus > 0" : "E0 = 0");
        table_free(&t);
        return 3;
    }
    if (o.out && !(out = fopen(o.out, "w"))) {
        fprintf(stderr, "recip-prony: %s: %s\n", o.out, strerror(errno));
        table_free(&t);
        return 2;
    }
    write_cards(out, &o, &t, &s, n, &r);
    if (out != stdout) fclose(out);
    fprintf(stderr, "recip-prony: %d arm%s, rms relative residual %.3g%% (E' %.3g%%, E'' %.3g%%), "
            "largest %.3g%%\n", s.n, s.n == 1 ? "" : "s", 100 * r.rms, 100 * r.rms1, 100 * r.rms2, 100 * r.max);
    if (o.arms) {
        FILE *a = fopen(o.arms, "w");
        int k;
        if (!a) { fprintf(stderr, "recip-prony: %s: %s\n", o.arms, strerror(errno)); table_free(&t); return 2; }
        fprintf(a, "# recip-prony arms of %s: k tau_k/s E_k/Pa (k = 0: E0, tau inf)\n", o.table);
        fprintf(a, "0 inf %.17g\n", s.e0);
        for (k = 0; k < s.n; k++) fprintf(a, "%d %.17g %.17g\n", k + 1, s.tau[k], s.e[k]);
        fclose(a);
    }
    rc = o.plot ? write_plot(&o, &t, &s, &r) : 0;
    table_free(&t);
    return rc;
}
