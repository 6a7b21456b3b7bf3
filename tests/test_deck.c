/* test_deck.c -- unit tests of the deck reader (src/deck*.c).
 *
 * Good decks are read from memory and every number checked; bad decks are
 * counted (the messages themselves are checked by tests/bad.sh); the echo
 * must read back to the same deck.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "deck.h"
#include "suggest.h"

/* Fail unless the doubles a and b are equal, printing both. */
#define EQ(a, b)                                                              \
    do {                                                                      \
        double a_ = (a), b_ = (b);                                            \
        if (!(a_ == b_))                                                      \
            fail_msg("%s = %.17g, expected %s = %.17g", #a, a_, #b, b_);      \
    } while (0)

/* Fail unless |a - b| <= rel |b|, printing both. */
#define NEAR(a, b, rel)                                                       \
    do {                                                                      \
        double a_ = (a), b_ = (b);                                            \
        if (!(fabs(a_ - b_) <= (rel) * fabs(b_)))                             \
            fail_msg("%s = %.17g, expected %s = %.17g", #a, a_, #b, b_);      \
    } while (0)

/* Append to buf (size bytes) the card kw with the fields given (NULL
 * ends them), each right-justified in its 10 columns. */
static void card(char *buf, size_t size, const char *kw, ...)
{
    va_list ap;
    const char *f;
    size_t n = strlen(buf);
    int m = snprintf(buf + n, size - n, "%-10s", kw);
    assert_true(m > 0 && (size_t)m < size - n);
    va_start(ap, kw);
    while ((f = va_arg(ap, const char *)) != NULL) {
        n = strlen(buf);
        snprintf(buf + n, size - n, "%10s", f);
    }
    va_end(ap);
    n = strlen(buf);
    while (n > 0 && buf[n - 1] == ' ')
        buf[--n] = '\0';
    snprintf(buf + n, size - n, "\n");
}

/* Read the NUL-terminated deck text, without messages. */
static int rd(const char *text, deck_t *d)
{
    return deck_read_mem("t.deck", text, strlen(text), d, NULL);
}

/* Read the deck text; its messages go to a malloc'd string in *msg. */
static int rd_msg(const char *text, deck_t *d, char **msg)
{
    size_t len = 0;
    FILE *f = open_memstream(msg, &len);
    int n;
    assert_non_null(f);
    n = deck_read_mem("t.deck", text, strlen(text), d, f);
    fclose(f);
    return n;
}

/* Count the lines of s. */
static int nlines(const char *s)
{
    int n = 0;
    for (; *s; s++)
        n += *s == '\n';
    return n;
}

/* Fail unless a and b are the same deck, field by field (path aside). */
static void assert_same(const deck_t *a, const deck_t *b)
{
    int i, s;
    assert_string_equal(a->title, b->title);
    EQ(a->e0_einf, b->e0_einf);
    EQ(a->nu, b->nu);
    EQ(a->r, b->r);
    assert_int_equal(a->adhesion, b->adhesion);
    EQ(a->mu_t, b->mu_t);
    EQ(a->cutoff, b->cutoff);
    assert_int_equal(a->load, b->load);
    EQ(a->fn_hat, b->fn_hat);
    assert_int_equal(a->approach, b->approach);
    EQ(a->dmax, b->dmax);
    EQ(a->dmin, b->dmin);
    EQ(a->v_app, b->v_app);
    EQ(a->dstep, b->dstep);
    assert_int_equal(a->sliding, b->sliding);
    EQ(a->v_hat, b->v_hat);
    EQ(a->stroke, b->stroke);
    assert_int_equal(a->ncycles, b->ncycles);
    EQ(a->sstep, b->sstep);
    EQ(a->wtol, b->wtol);
    assert_int_equal(a->velprof, b->velprof);
    assert_int_equal(a->has_delta_fix, b->has_delta_fix);
    EQ(a->delta_fix, b->delta_fix);
    EQ(a->h, b->h);
    EQ(a->width, b->width);
    EQ(a->depth, b->depth);
    EQ(a->growth, b->growth);
    EQ(a->fine, b->fine);
    assert_int_equal(a->bbar, b->bbar);
    assert_int_equal(a->solver, b->solver);
    EQ(a->epsabs, b->epsabs);
    EQ(a->epsrel, b->epsrel);
    assert_int_equal(a->maxit, b->maxit);
    assert_int_equal(a->ncut, b->ncut);
    assert_int_equal(a->nsnap, b->nsnap);
    for (i = 0; i < a->nsnap; i++)
        EQ(a->snap[i], b->snap[i]);
    assert_int_equal(a->every, b->every);
    assert_int_equal(a->nvtk, b->nvtk);
    for (i = 0; i < a->nvtk; i++)
        EQ(a->vtk[i], b->vtk[i]);
    assert_int_equal(a->nprony, b->nprony);
    for (i = 0; i < a->nprony; i++) {
        EQ(a->prony_w[i], b->prony_w[i]);
        EQ(a->prony_tau[i], b->prony_tau[i]);
    }
    assert_true(a->swept_blank == b->swept_blank);
    assert_int_equal(a->nsweep, b->nsweep);
    for (s = 0; s < a->nsweep; s++) {
        const deck_sweep *x = &a->sweep[s], *y = &b->sweep[s];
        int nv = x->mode == DECK_LIST ? x->n : 2;
        assert_string_equal(x->name, y->name);
        assert_int_equal(x->mode, y->mode);
        assert_int_equal(x->n, y->n);
        for (i = 0; i < nv; i++)
            EQ(x->v[i], y->v[i]);
    }
}

/* The smallest good deck, as lines. */
#define MAT  "MATERIAL         0.1      0.49\n"
#define IND  "INDENTER         100\n"
#define LOAD "LOAD           0.012\n"
#define MIN_DECK MAT IND LOAD "END\n"
#define B10  "          "

/* ---------------------------------------------------------------- tests */

static void test_defaults(void **state)
{
    deck_t d;
    (void)state;
    memset(&d, 0x55, sizeof d);
    deck_defaults(&d);
    assert_string_equal(d.path, "");
    assert_string_equal(d.title, "");
    EQ(d.e0_einf, 1.0);
    EQ(d.nu, 0.49);
    EQ(d.r, 100.0);
    assert_int_equal(d.adhesion + d.load + d.approach + d.sliding, 0);
    EQ(d.mu_t, 1.0);
    EQ(d.cutoff, 0.0);
    EQ(d.dmin, -10.0);
    EQ(d.v_app, 1.0);
    assert_int_equal(d.ncycles, 5);
    EQ(d.wtol, 0.0);
    assert_int_equal(d.velprof, DECK_STEP);
    assert_int_equal(d.has_delta_fix, 0);
    EQ(d.growth, 0.0);
    EQ(d.rtol, 1e-2);
    assert_int_equal(d.history, DECK_HIST_QUADRATIC);
    assert_int_equal(d.cyc_check, DECK_CHECK_AUTO);
    assert_int_equal(d.bbar, 1);
    assert_int_equal(d.solver, DECK_SURFACE);
    EQ(d.epsabs, 1e-10);
    EQ(d.epsrel, 1e-8);
    assert_int_equal(d.maxit, 50);
    assert_int_equal(d.ncut, 8);
    assert_int_equal(d.every, 1);
    assert_int_equal(d.nsnap + d.nvtk + d.nprony + d.nsweep, 0);
    assert_int_equal(deck_ntasks(&d), 1);
}

static void test_minimal(void **state)
{
    deck_t d;
    (void)state;
    assert_int_equal(rd(MIN_DECK, &d), 0);
    assert_string_equal(d.path, "t.deck");
    EQ(d.e0_einf, 0.1);
    EQ(d.nu, 0.49);
    EQ(d.r, 100);
    assert_int_equal(d.load, 1);
    EQ(d.fn_hat, 0.012);
}

/* Fortran notation: D exponents, bare points, signs. */
static void test_fortran_numbers(void **state)
{
    deck_t d;
    char *msg = NULL;
    (void)state;
    assert_int_equal(rd_msg("MATERIAL    1.0D-1       .25\n"
                            "INDENTER  5.\n"
                            "LOAD      -3\n"
                            "MESH       1.0d-4    +2E+2     3.E1       1.5"
                            "     -0.0E0\n"
                            "SOLVER    full      1.0E-4    1d-6      7.0       0.\n"
                            "END\n", &d, &msg), 0);
    free(msg);
    EQ(d.e0_einf, 0.1);
    EQ(d.nu, 0.25);
    EQ(d.r, 5.0);
    EQ(d.fn_hat, -3.0);
    EQ(d.h, 1e-4);
    EQ(d.width, 200.0);
    EQ(d.depth, 30.0);
    EQ(d.growth, 1.5);
    EQ(d.fine, 0.0);
    assert_int_equal(d.solver, DECK_FULL);
    EQ(d.epsabs, 1e-4);
    EQ(d.epsrel, 1e-6);
    assert_int_equal(d.maxit, 7);
    assert_int_equal(d.ncut, 0);

    /* 1E-300 is small but normal: fine; 1E-999 and 1.0-4 are not */
    assert_int_equal(rd(MAT IND "LOAD      1E-300\nEND\n", &d), 0);
    EQ(d.fn_hat, 1e-300);
    assert_int_equal(rd(MAT IND "LOAD      0E-999\nEND\n", &d), 0);
    EQ(d.fn_hat, 0.0);
    assert_int_equal(rd(MAT IND "LOAD      1E-999\nEND\n", &d), 1);
    assert_int_equal(rd(MAT IND "LOAD      1.0-4\nEND\n", &d), 1);
    assert_int_equal(rd(MAT IND "LOAD      1.0E\nEND\n", &d), 1);
    assert_int_equal(rd(MAT IND "LOAD      .\nEND\n", &d), 1);
    assert_int_equal(rd(MAT IND "LOAD      0x10\nEND\n", &d), 1);
    assert_int_equal(rd(MAT IND "LOAD      1,5\nEND\n", &d), 1);
    assert_int_equal(rd(MAT IND "LOAD      infinity\nEND\n", &d), 1);
}

/* Integer fields take 3, 3. and 3.0 but not 3.5. */
static void test_integers(void **state)
{
    deck_t d;
    (void)state;
    assert_int_equal(rd(MAT IND LOAD "SLIDING          1.0        20        3.\nEND\n",
                        &d), 0);
    assert_int_equal(d.ncycles, 3);
    assert_int_equal(rd(MAT IND LOAD "SLIDING          1.0        20       3.0\nEND\n",
                        &d), 0);
    assert_int_equal(d.ncycles, 3);
    assert_int_equal(rd(MAT IND LOAD "SLIDING          1.0        20       1E1\nEND\n",
                        &d), 0);
    assert_int_equal(d.ncycles, 10);
    assert_int_equal(rd(MAT IND LOAD "SLIDING          1.0        20       3.5\nEND\n",
                        &d), 1);
    assert_int_equal(rd(MAT IND LOAD "SLIDING          1.0        20        -1\nEND\n",
                        &d), 1);
    assert_int_equal(rd(MAT IND LOAD "SLIDING          1.0  20      1000000000\nEND\n",
                        &d), 1);
    assert_int_equal(rd(MAT IND LOAD "OUTPUT         EVERY        10\nEND\n", &d), 0);
    assert_int_equal(d.every, 10);
}

/* A blank field takes its default; a value may sit anywhere in its field. */
static void test_blank_defaults(void **state)
{
    deck_t d;
    (void)state;
    assert_int_equal(rd("MATERIAL\nINDENTER\nADHESION\nLOAD      0\n"
                        "SLIDING   2         30\nMESH\nSOLVER\nEND\n", &d), 0);
    EQ(d.e0_einf, 1.0);
    EQ(d.nu, 0.49);
    EQ(d.r, 100.0);
    assert_int_equal(d.adhesion, 1);
    EQ(d.mu_t, 1.0);
    EQ(d.cutoff, 0.0);
    EQ(d.v_hat, 2.0);
    EQ(d.stroke, 30.0);
    assert_int_equal(d.ncycles, 5);
    EQ(d.sstep, 0.0);
    EQ(d.wtol, 0.0);
    assert_int_equal(d.velprof, DECK_STEP);
    assert_int_equal(d.has_delta_fix, 0);
    EQ(d.growth, 0.0);
    EQ(d.rtol, 1e-2);
    assert_int_equal(d.history, DECK_HIST_QUADRATIC);
    assert_int_equal(d.cyc_check, DECK_CHECK_AUTO);
    assert_int_equal(d.bbar, 1);
    assert_int_equal(d.solver, DECK_SURFACE);
    assert_int_equal(d.maxit, 50);

    /* blank NU between given fields; left-justified and centred values */
    assert_int_equal(rd("MATERIAL  0.2\nINDENTER    50\n"
                        "APPROACH  1.5                 3\nEND\n", &d), 0);
    EQ(d.e0_einf, 0.2);
    EQ(d.nu, 0.49);
    EQ(d.r, 50.0);
    EQ(d.dmax, 1.5);
    EQ(d.dmin, -10.0);
    EQ(d.v_app, 3.0);
    EQ(d.dstep, 0.0);

    /* a value of 10 characters fills its field */
    assert_int_equal(rd(MAT "INDENTER  100.000001\n" LOAD "END\n", &d), 0);
    EQ(d.r, 100.000001);
}

/* Keywords and keyword values in any case. */
static void test_case(void **state)
{
    deck_t d;
    (void)state;
    assert_int_equal(rd("material         0.3\nInDeNtEr        20\n"
                        "adhesion         2.0\nload           0.01\n"
                        "Sliding          1.0        10" B10 B10 B10 "      sine\n"
                        "mesh      " B10 B10 B10 B10 B10 "       off\n"
                        "solver    Full\noutput    snap         1.5\n"
                        "sweep     v_hat     Log       0.1       10          3\n"
                        "End\n", &d), 0);
    EQ(d.e0_einf, 0.3);
    EQ(d.r, 20.0);
    EQ(d.mu_t, 2.0);
    assert_int_equal(d.velprof, DECK_SINE);
    assert_int_equal(d.bbar, 0);
    assert_int_equal(d.solver, DECK_FULL);
    assert_int_equal(d.nsnap, 1);
    EQ(d.snap[0], 1.5);
    assert_int_equal(d.nsweep, 1);
    assert_string_equal(d.sweep[0].name, "V_HAT");
    assert_int_equal(d.sweep[0].mode, DECK_LOG);
}

/* $ comments: whole lines, the rest of a line, inside TITLE, past col 80. */
static void test_comments(void **state)
{
    deck_t d;
    char *msg = NULL;
    (void)state;
    assert_int_equal(rd_msg("$ a comment line\n"
                            "$MATERIAL  9.9  bogus card in a comment\n"
                            "\n   \n"
                            "TITLE     my run $ not part of the title\n"
                            "MATERIAL         0.1$     0.3\n"
                            "INDENTER         100      $ tabs\tand UTF-8 \xc2\xb5 here\n"
                            "LOAD           0.012                                                 "
                            "     $ past column 80 inside a comment\n"
                            "$\n"
                            "END       $ the end\n", &d, &msg), 0);
    free(msg);
    assert_string_equal(d.title, "my run");
    EQ(d.e0_einf, 0.1);
    EQ(d.nu, 0.49);              /* the 0.3 was in the comment */
    EQ(d.r, 100);
    EQ(d.fn_hat, 0.012);
}

/* CRLF reads as LF; a last line without newline is fine. */
static void test_crlf_and_last_line(void **state)
{
    static const char lf[] = "TITLE     crlf\n" MAT IND LOAD
        "SLIDING          1.0        20\nOUTPUT    SNAP         0.5\nEND\n";
    char crlf[512];
    deck_t a, b;
    size_t i, k = 0;
    (void)state;
    for (i = 0; lf[i]; i++) {
        if (lf[i] == '\n')
            crlf[k++] = '\r';
        crlf[k++] = lf[i];
    }
    crlf[k] = '\0';
    assert_int_equal(rd(lf, &a), 0);
    assert_int_equal(rd(crlf, &b), 0);
    assert_same(&a, &b);
    assert_string_equal(b.title, "crlf");

    /* without the final newline, with and without CR */
    assert_int_equal(rd(MAT IND LOAD "END", &b), 0);
    assert_int_equal(rd(MAT IND LOAD "END\r", &b), 0);
    assert_int_equal(rd(MAT IND "LOAD           0.012", &b), 1);   /* no END */
    EQ(b.fn_hat, 0.012);
}

static void test_title(void **state)
{
    char text[512];
    deck_t d;
    (void)state;
    /* 70 characters in columns 11-80, trailing blanks cut */
    snprintf(text, sizeof text, "TITLE     %s   \n" MIN_DECK,
             "Hertz line contact, R/eps = 100, F_hat = 0.012 (the default deck)!!");
    assert_int_equal(rd(text, &d), 0);
    assert_string_equal(d.title, "Hertz line contact, R/eps = 100, F_hat = 0.012 "
                        "(the default deck)!!");
    snprintf(text, sizeof text, "TITLE     %.70s\n" MIN_DECK,
             "0123456789012345678901234567890123456789012345678901234567890123456789");
    assert_int_equal(rd(text, &d), 0);
    assert_int_equal(strlen(d.title), 70);
    assert_int_equal(rd("TITLE\n" MIN_DECK, &d), 0);
    assert_string_equal(d.title, "");
    assert_int_equal(rd("TITLE        indented\n" MIN_DECK, &d), 0);
    assert_string_equal(d.title, "   indented");
}

/* OUTPUT, PRONY and SWEEP LIST add up over several cards. */
static void test_repeatable(void **state)
{
    char t[4096] = MAT IND LOAD;
    deck_t d;
    (void)state;
    card(t, sizeof t, "OUTPUT", "SNAP", "0", "0.5", "1", "2", "4", "8", NULL);
    card(t, sizeof t, "OUTPUT", "snap", "16", "", "32", NULL);
    card(t, sizeof t, "OUTPUT", "VTK", "0", "100", NULL);
    card(t, sizeof t, "OUTPUT", "VTK", "200", NULL);
    card(t, sizeof t, "OUTPUT", "EVERY", "5", NULL);
    card(t, sizeof t, "PRONY", "0.5", "0.1", NULL);
    card(t, sizeof t, "PRONY", "0.25", "1", NULL);
    card(t, sizeof t, "PRONY", "0.25", "10", NULL);
    card(t, sizeof t, "SWEEP", "FN_HAT", "LIST", "0.001", "0.002", "0.003",
         "0.004", "0.005", NULL);
    card(t, sizeof t, "SWEEP", "FN_HAT", "LIST", "0.006", "0.007", NULL);
    card(t, sizeof t, "END", NULL);
    assert_int_equal(rd(t, &d), 0);
    assert_int_equal(d.nsnap, 8);
    EQ(d.snap[1], 0.5);
    EQ(d.snap[6], 16);
    EQ(d.snap[7], 32);
    assert_int_equal(d.nvtk, 3);
    EQ(d.vtk[2], 200);
    assert_int_equal(d.every, 5);
    assert_int_equal(d.nprony, 3);
    EQ(d.prony_w[1], 0.25);
    EQ(d.prony_tau[2], 10);
    assert_int_equal(d.nsweep, 1);
    assert_int_equal(d.sweep[0].n, 7);
    EQ(d.sweep[0].v[6], 0.007);
    assert_int_equal(deck_ntasks(&d), 7);
}

/* Two names: every combination, the last name fastest. */
static void test_sweep_tasks(void **state)
{
    char t[2048] = MAT IND "ADHESION         1.0\n" LOAD;
    static const double v[3] = { 0.1, 10, 1000 }, mu[2] = { 1, 6.08 };
    deck_t d, e;
    long k;
    (void)state;
    card(t, sizeof t, "SLIDING", "1.0", "20", NULL);
    card(t, sizeof t, "SWEEP", "V_HAT", "LIST", "0.1", "10", "1000", NULL);
    card(t, sizeof t, "SWEEP", "MU_T", "LIST", "1", "6.08", NULL);
    card(t, sizeof t, "END", NULL);
    assert_int_equal(rd(t, &d), 0);
    assert_int_equal(deck_ntasks(&d), 6);
    for (k = 0; k < 6; k++) {
        e = d;
        assert_int_equal(deck_task(&e, k), 0);
        EQ(e.v_hat, v[k / 2]);
        EQ(e.mu_t, mu[k % 2]);
        EQ(e.v_app, 1.0);          /* V_HAT is the sliding speed here */
        EQ(e.fn_hat, 0.012);
    }
    e = d;
    assert_int_equal(deck_task(&e, 6), -1);
    assert_int_equal(deck_task(&e, -1), -1);
    EQ(e.v_hat, 1.0);              /* left alone */

    /* without SLIDING, V_HAT is the approach speed; one task without SWEEP */
    assert_int_equal(rd(MAT IND "APPROACH           1\n"
                        "SWEEP     V_HAT     LIST         2         3\nEND\n", &d), 0);
    assert_int_equal(deck_task(&d, 1), 0);
    EQ(d.v_app, 3);
    EQ(d.v_hat, 0);
    assert_int_equal(rd(MIN_DECK, &d), 0);
    assert_int_equal(deck_ntasks(&d), 1);
    assert_int_equal(deck_task(&d, 0), 0);
    assert_int_equal(deck_task(&d, 1), -1);

    /* three names, each field set by its name */
    t[0] = '\0';
    card(t, sizeof t, "MATERIAL", NULL);
    card(t, sizeof t, "INDENTER", NULL);
    card(t, sizeof t, "LOAD", "0", NULL);
    card(t, sizeof t, "SLIDING", "1", "2", NULL);
    card(t, sizeof t, "SWEEP", "NU", "LIST", "0.3", "0.4", NULL);
    card(t, sizeof t, "SWEEP", "STROKE/EPS", "LIN", "10", "30", "3", NULL);
    card(t, sizeof t, "SWEEP", "H/EPS", "LIST", "0.25", "0.125", NULL);
    card(t, sizeof t, "END", NULL);
    assert_int_equal(rd(t, &d), 0);
    assert_int_equal(deck_ntasks(&d), 12);
    assert_int_equal(deck_task(&d, 11), 0);
    EQ(d.nu, 0.4);
    EQ(d.stroke, 30);
    EQ(d.h, 0.125);
    assert_int_equal(deck_task(&d, 8), 0);   /* 8 = 1*6 + 1*2 + 0 */
    EQ(d.nu, 0.4);
    EQ(d.stroke, 20);
    EQ(d.h, 0.25);
}

/* LOG: start (end/start)^(i/(n-1)); LIN likewise; ends exact. */
static void test_log_lin_spacing(void **state)
{
    char t[2048] = MAT IND;
    deck_t d;
    int i;
    static const double logv[5] = { 0.01, 0.1, 1, 10, 100 };
    static const double linv[5] = { -0.01, -0.005, 0, 0.005, 0.01 };
    (void)state;
    card(t, sizeof t, "LOAD", "0", NULL);
    card(t, sizeof t, "SLIDING", "1", "2", NULL);
    card(t, sizeof t, "SWEEP", "V_HAT", "LOG", "0.01", "100", "5", NULL);
    card(t, sizeof t, "END", NULL);
    assert_int_equal(rd(t, &d), 0);
    assert_int_equal(deck_ntasks(&d), 5);
    for (i = 0; i < 5; i++) {
        assert_int_equal(deck_task(&d, i), 0);
        NEAR(d.v_hat, logv[i], 1e-14);
    }
    EQ(d.v_hat, 100);              /* the end exactly */
    assert_int_equal(deck_task(&d, 0), 0);
    EQ(d.v_hat, 0.01);

    t[0] = '\0';
    card(t, sizeof t, "MATERIAL", NULL);
    card(t, sizeof t, "INDENTER", NULL);
    card(t, sizeof t, "LOAD", "0", NULL);
    card(t, sizeof t, "SWEEP", "FN_HAT", "LIN", "-0.01", "0.01", "5", NULL);
    card(t, sizeof t, "SWEEP", "R/EPS", "LOG", "100", "1000", "1", NULL);
    card(t, sizeof t, "END", NULL);
    assert_int_equal(rd(t, &d), 0);
    assert_int_equal(deck_ntasks(&d), 5);
    for (i = 0; i < 5; i++) {
        assert_int_equal(deck_task(&d, i), 0);
        assert_true(fabs(d.fn_hat - linv[i]) <= 1e-17);
        EQ(d.r, 100);              /* count 1 gives the start */
    }
}

/* Build the decks of test_echo_roundtrip into t[i] (1024 bytes each). */
static int roundtrip_decks(char t[][1024])
{
    size_t z = 1024;
    strcpy(t[0], MIN_DECK);

    strcpy(t[1], "TITLE     every card, every field\n");
    card(t[1], z, "MATERIAL", "0.0625", "0.4999", NULL);
    card(t[1], z, "INDENTER", "1234.5", NULL);
    card(t[1], z, "ADHESION", "6.08", "2.5", NULL);
    card(t[1], z, "LOAD", "-0.00026", NULL);
    card(t[1], z, "SLIDING", "0.012345", "123456789", "12", "0.0625", "1.0E-12",
         "SINE", NULL);
    card(t[1], z, "MESH", "0.0625", "2000", "1000.25", "1.025", "40", "OFF", NULL);
    card(t[1], z, "SOLVER", "FULL", "0", "1E-13", "200", "12", NULL);
    card(t[1], z, "OUTPUT", "SNAP", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", NULL);
    card(t[1], z, "OUTPUT", "SNAP", "0.7", "1E-30", NULL);
    card(t[1], z, "OUTPUT", "EVERY", "3", NULL);
    card(t[1], z, "OUTPUT", "VTK", "0", "10", "100", "1000", "10000", "100000", NULL);
    card(t[1], z, "OUTPUT", "VTK", "1000000", NULL);
    card(t[1], z, "PRONY", "0.33333333", "0.1", NULL);
    card(t[1], z, "PRONY", "0.66666667", "10", NULL);
    card(t[1], z, "SWEEP", "V_HAT", "LIST", "1", "2", "3", "4", "5", NULL);
    card(t[1], z, "SWEEP", "V_HAT", "LIST", "1E30", "1E-30", NULL);
    card(t[1], z, "SWEEP", "MU_T", "LOG", "1", "6.08", "7", NULL);
    card(t[1], z, "SWEEP", "NU", "LIN", "0.3", "0.45", "4", NULL);
    card(t[1], z, "END", NULL);

    strcpy(t[2], MAT IND
           "APPROACH  2.5       -5.       0.12345678 .0000001\n");
    card(t[2], z, "SWEEP", "E0/EINF", "LIST", ".12345E-5", "1.0D0", NULL);
    card(t[2], z, "END", NULL);

    strcpy(t[3], MAT IND);
    card(t[3], z, "APPROACH", "2.5", NULL);
    card(t[3], z, "SLIDING", "1", "20", "", "", "0.01", "step", "-1.5", NULL);
    card(t[3], z, "SWEEP", "STROKE/EPS", "LIN", "10", "100", "10", NULL);
    card(t[3], z, "END", NULL);

    /* values of 10 characters (found by tools/fuzz.sh: LOAD -1.2345E-5 and
     * INDENTER 1234567890 echoed as -1.234E-5 and 1.23457E9): the echo
     * keeps them exact, the field before one moved a column left */
    t[4][0] = '\0';
    card(t[4], z, "MATERIAL", ".123456789", "0.49", NULL);
    card(t[4], z, "INDENTER", "1234567890", NULL);
    card(t[4], z, "LOAD", "-1.2345E-5", NULL);
    card(t[4], z, "SLIDING", "1.2345E-7 ", "1.2345E-37", "       3  ", "1.2345E-7 ",
         "1.2345E-27", "SINE", NULL);
    card(t[4], z, "SWEEP", "FN_HAT", "     LIST ", "-1.2345E-7", " 1.234E-7 ",
         "-1.2345E-7", "      1.2 ", "-1.2345E-7", NULL);
    card(t[4], z, "END", NULL);
    return 5;
}

/* deck_echo reads back to the same deck, and echoes itself. */
static void test_echo_roundtrip(void **state)
{
    char t[5][1024];
    int i, nd = roundtrip_decks(t);
    (void)state;
    for (i = 0; i < nd; i++) {
        deck_t a, b;
        char *e1 = NULL, *e2 = NULL, *msg = NULL;
        size_t n1 = 0, n2 = 0;
        FILE *f;
        int n = rd_msg(t[i], &a, &msg);
        if (n)
            fail_msg("deck %d: %s", i, msg);
        free(msg);
        f = open_memstream(&e1, &n1);
        deck_echo(&a, f);
        fclose(f);
        msg = NULL;
        n = rd_msg(e1, &b, &msg);
        if (n)
            fail_msg("echo of deck %d: %s\n%s", i, msg, e1);
        free(msg);
        assert_same(&a, &b);
        f = open_memstream(&e2, &n2);
        deck_echo(&b, f);
        fclose(f);
        assert_string_equal(e1, e2);
        free(e1);
        free(e2);
    }
}

/* The echo layout: header, comment of field names, 10-column fields. */
static void test_echo_layout(void **state)
{
    deck_t d;
    char *e = NULL, *l;
    size_t n = 0;
    FILE *f;
    (void)state;
    assert_int_equal(rd("TITLE     x\n" MAT "INDENTER  0.12345678\n" LOAD "END\n",
                        &d), 0);
    f = open_memstream(&e, &n);
    deck_echo(&d, f);
    fclose(f);
    assert_memory_equal(e, "$ recip deck, every default filled in\nTITLE     x\n",
                        50);
    assert_non_null(strstr(e, "$            E0/EINF        NU\n"
                           "MATERIAL         0.1      0.49\n"));
    assert_non_null(strstr(e, "INDENTER   .12345678\n"));
    assert_non_null(strstr(e, "\nSOLVER       SURFACE     1E-10      1E-8        50         8    0.0001      AUTO\n"));
    assert_non_null(strstr(e, "\nMESH               0         0         0         0         0        ON\n"));
    assert_non_null(strstr(e, "\nACCURACY        0.01 QUADRATIC         0        ON\n"));
    assert_non_null(strstr(e, "\nOUTPUT         EVERY         1\nEND\n"));
    assert_null(strstr(e, "ADHESION"));
    assert_null(strstr(e, "SLIDING"));
    for (l = e; *l; l = strchr(l, '\n') + 1)
        assert_true(strchr(l, '\n') - l <= 80);
    free(e);
}

/* Anything after END is ignored, even junk. */
static void test_after_end(void **state)
{
    static const char text[] = MIN_DECK "FOO   \t \x01\x02\xff\nMATERIAL 7\n";
    deck_t d;
    (void)state;
    assert_int_equal(deck_read_mem("t", text, sizeof text - 1, &d, NULL), 0);
    EQ(d.e0_einf, 0.1);
    /* a NUL byte after END, and a deck that is not NUL-terminated */
    assert_int_equal(deck_read_mem("t", MIN_DECK "\0\0", sizeof MIN_DECK + 1, &d,
                                   NULL), 0);
    assert_int_equal(deck_read_mem("t", MIN_DECK "garbage", sizeof MIN_DECK - 1,
                                   &d, NULL), 0);
}

/* Every error is counted: one per problem, all of them. */
static void test_error_counts(void **state)
{
    static const struct {
        const char *text;
        int nerr;
        const char *msg;
    } cases[] = {
        { "MATERIAL         2.0       0.6\nINDENTER           0\n"
          "LOAD\nEND\n", 4, "t.deck:3: LOAD: field 1 (FN_HAT) is blank" },
        { "MATERIAL         0.1       0.6\nINDENTER           0\n"
          "LOAD            abc\nEND\n", 3, "t.deck:3: LOAD: field 1 (FN_HAT) is \"abc\"" },
        { "", 1, "t.deck:1: DECK: empty deck" },
        { "$ only\n\n$ comments\n", 1, "t.deck:3: DECK: empty deck" },
        { "END\n", 3, "t.deck:1: DECK: neither LOAD nor APPROACH" },
        { MAT IND LOAD, 1, "t.deck:3: END: missing END" },
        { MAT IND "APPROACH         1.0\n" LOAD "END\n", 1,
          "t.deck:4: LOAD: given together with APPROACH (line 3)" },
        /* a misspelled card is reported once, not again as missing */
        { "MATRIAL          0.1\n" IND LOAD "END\n", 1, "did you mean MATERIAL?" },
        { "MAT              0.1\n" IND LOAD "END\n", 1, "did you mean MATERIAL?" },
        { MAT IND LOAD "SLDING             1        20\nEND\n", 1,
          "did you mean SLIDING?" },
        { MAT IND LOAD "ENDD\n", 1, "did you mean END?" },
        { MAT IND "LAOD           0.012\nEND\n", 1, "did you mean LOAD?" },
        { MAT "INDENTR          100\n" LOAD "SWEEP     R/EPS     LIST       100       200\n"
          "END\n", 1, "did you mean INDENTER?" },
        { MAT IND LOAD "SLIDNG             1        20\nRUNIN\nEND\n", 1,
          "did you mean SLIDING?" },
        { "FOO\n" MIN_DECK, 1, "expected one of TITLE, MATERIAL, INDENTER, ADHESION, "
          "LOAD, APPROACH, SLIDING, MESH, SOLVER, OUTPUT, PRONY, SWEEP, RUNIN, CYCLE, ADAPT, "
          "ACCURACY, SOLID, ARM, CYLINDER, WORK, FORCE, MOTION or END" },
        /* commas: one error a line, the card known */
        { MAT IND "LOAD      0,012\nEND\n", 1, "t.deck:3: LOAD: comma in column 12" },
        { MAT "INDENTER, 100\n" LOAD "END\n", 1,
          "t.deck:2: INDENTER: comma in column 9, expected fixed columns" },
        { "TITLE     Hertz, line contact\n" MIN_DECK, 0, "" },
        { MAT "INDENTER\t100\n" LOAD "END\n", 1, "tab character in column 9" },
        { MAT "   INDENTER      100\n" LOAD "END\n", 1, "starts in column 4" },
        { MAT "INDENTER100\n" LOAD "END\n", 1, "runs past column 10" },
        { MAT IND "LOAD         0.0120.012\nEND\n", 1,
          "text \"0.0120.012\" runs across the boundary of columns 20 and 21" },
        { MAT IND "LOAD      0.01 2\nEND\n", 1, "without blanks inside" },
        { MAT IND LOAD "SWEEP     FN_HAT    LIST\nEND\n", 1, "has no values" },
        { MAT IND LOAD "SWEEP     FN_HAT    LOG       0.01       0.1         0\nEND\n",
          1, "COUNT" },
        { MAT IND LOAD "SWEEP     FN_HAT    LOG       0.01       0.1\nEND\n",
          1, "field 5 (COUNT) is blank" },
        { MAT IND LOAD "SWEEP     FN_HAT    LIN       0.01       0.1        1000\n"
          "SWEEP     NU        LIN        0.1       0.2        1000\n"
          "SWEEP     R/EPS     LIN         10        20        1000\nEND\n",
          1, "more than 1000000 tasks" },
        { MAT IND LOAD "SWEEP     V_HAT     LIST         1\nEND\n", 1,
          "V_HAT needs the SLIDING or APPROACH card" },
        { MAT IND LOAD "SWEEP     STROKEEPS LIST         1\nEND\n", 1,
          "did you mean STROKE/EPS?" },
        { MAT IND LOAD "SWEEP     STROKE    LIST         1\nEND\n", 1,
          "STROKE needs the MOTION card" },
        { "MATERIAL         1.0\n" IND LOAD "PRONY            0.5         1\n"
          "PRONY            0.5         2\nEND\n", 1, "t.deck:4: PRONY: arms given with E0/EINF = 1" },
        { MAT IND LOAD "PRONY            0.5         1\n"
          "PRONY           0.25         2\nEND\n", 1, "t.deck:5: PRONY: the WEIGHTs of the 2 arms sum to 0.75" },
        { MAT IND LOAD "PRONY      0.4999995         1\n"
          "PRONY            0.5         2\nEND\n", 0, "" },   /* within 1e-6 */
        { MAT IND LOAD "PRONY        0.49999         1\n"
          "PRONY            0.5         2\nEND\n", 1, "sum to 0.99999," },
        { "MATERIAL\n" IND LOAD "PRONY              1         1\n"
          "SWEEP     E0/EINF   LIST       0.1       1.0\nEND\n", 1,
          "E0/EINF swept up to 1" },
        { MAT IND LOAD "SLIDING            1        20" B10 B10 B10 B10 "       0.5\nEND\n",
          1, "DELTA/EPS) is given together with LOAD" },
        { MAT IND "APPROACH           1\n"
          "SLIDING            1        20" B10 B10 B10 B10 "       0.5\nEND\n",
          0, "" },
        { MAT IND LOAD "OUTPUT    EVERY          2\nOUTPUT    EVERY          3\nEND\n",
          1, "EVERY given again (first on line 4)" },
        { MAT IND LOAD "OUTPUT    PLOT\nEND\n", 1, "expected SNAP, EVERY, VTK or SNAPX" },
        { MAT IND LOAD "OUTPUT    SNAP        -1\nEND\n", 1, "T_HAT >= 0" },
        { MAT IND LOAD "MESH      " B10 B10 B10 B10 B10 "       ONN\nEND\n",
          1, "expected OFF or ON" },
        { MAT IND LOAD "END       x\n", 1, "after END" },
        { MAT IND LOAD "          0.1\nEND\n", 1, "no keyword in columns 1-10" },
        { MAT "INDENTER         100\x7f\n" LOAD "END\n", 1, "control character 0x7F" },
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        deck_t d;
        char *msg = NULL;
        int n = rd_msg(cases[i].text, &d, &msg);
        if (n != cases[i].nerr || nlines(msg) != n || !strstr(msg, cases[i].msg))
            fail_msg("case %d: %d errors, expected %d with \"%s\":\n%s", (int)i, n,
                     cases[i].nerr, cases[i].msg, msg);
        free(msg);
    }
}

/* A free-format deck: one error per line, each naming its line and card,
 * the format explained once, with the line laid out in columns; no error
 * about the cards it names being missing. */
static void test_free_format(void **state)
{
    static const char text[] =
        "*HEADING\n"
        "MATERIAL, 0.1, 0.49\n"
        "INDENTER,100.0\n"
        "load,   0.012 $ a comment, with a comma\n"
        "END\n";
    char *msg = NULL, *p;
    deck_t d;
    int n, k = 0;
    (void)state;
    n = rd_msg(text, &d, &msg);
    assert_int_equal(n, 4);
    assert_int_equal(nlines(msg), 4);
    assert_non_null(strstr(msg, "t.deck:1: *HEADING: unknown card"));
    assert_non_null(strstr(msg, "t.deck:2: MATERIAL: comma in column 9, expected "
                                "fixed columns: cards are not free format"));
    assert_non_null(strstr(msg, "as in \"MATERIAL         0.1      0.49\""));
    assert_non_null(strstr(msg, "t.deck:3: INDENTER: comma in column 9, expected "
                                "fixed 10-column fields without commas (see line 2)"));
    assert_non_null(strstr(msg, "t.deck:4: LOAD: comma in column 5"));
    for (p = msg; (p = strstr(p, "free format")) != NULL; p++)
        k++;
    assert_int_equal(k, 1);
    free(msg);
    /* the layout shown reads back */
    assert_int_equal(rd("MATERIAL         0.1      0.49\n" IND LOAD "END\n", &d), 0);
    /* a blank field between two commas stays blank; a value too wide for
     * its field, no layout */
    n = rd_msg("MATERIAL,,0.3\n" IND LOAD "END\n", &d, &msg);
    assert_int_equal(n, 1);
    assert_non_null(strstr(msg, "as in \"MATERIAL  " B10 "       0.3\""));
    free(msg);
    n = rd_msg("MATERIAL, 0.1000000000\n" IND LOAD "END\n", &d, &msg);
    assert_int_equal(n, 1);
    assert_null(strstr(msg, "as in"));
    free(msg);
}

/* suggest_word, the reader's and the command line's "did you mean". */
static void test_suggest(void **state)
{
    static const char *const opt[] = { "-o", "-q", "--echo", "--list", "--task",
                                       "--collect", "--restart", "--help",
                                       "--version" };
    (void)state;
    assert_string_equal(suggest_word("--restrat", opt, 9), "--restart");
    assert_string_equal(suggest_word("--colect", opt, 9), "--collect");
    assert_string_equal(suggest_word("-restart", opt, 9), "--restart");
    assert_string_equal(suggest_word("--res", opt, 9), "--restart");
    assert_null(suggest_word("-x", opt, 9));          /* -o and -q: which? */
    assert_null(suggest_word("--frobnicate", opt, 9));
}

/* A megabyte line is one error, and the rest of the deck is still read. */
static void test_long_line(void **state)
{
    size_t n = 1 << 20, k;
    char *t = malloc(n + 256), *msg = NULL;
    deck_t d;
    (void)state;
    assert_non_null(t);
    k = (size_t)sprintf(t, "TITLE     ");
    memset(t + k, 'x', n);
    k += n;
    k += (size_t)sprintf(t + k, "\n" MIN_DECK);
    assert_int_equal(rd_msg(t, &d, &msg), 1);
    assert_non_null(strstr(msg, "t.deck:1: TITLE: text past column 80"));
    assert_int_equal(strlen(d.title), 70);
    EQ(d.fn_hat, 0.012);
    free(msg);
    /* the same line with no newline at all, of NUL bytes */
    memset(t, 0, n);
    assert_int_equal(deck_read_mem("t", t, n, &d, NULL), 5); /* + 4 missing */
    free(t);
}

/* After DECK_MAXERR messages, one "too many errors" line; all counted. */
static void test_too_many_errors(void **state)
{
    char *t = malloc(200 * 32), *msg = NULL;
    deck_t d;
    int i, n;
    (void)state;
    assert_non_null(t);
    t[0] = '\0';
    for (i = 0; i < 150; i++)
        strcat(t, "FOO\n");
    strcat(t, MIN_DECK);
    n = rd_msg(t, &d, &msg);
    assert_int_equal(n, 150);
    assert_int_equal(nlines(msg), DECK_MAXERR + 1);
    assert_non_null(strstr(msg, "too many errors"));
    free(msg);
    free(t);
}

/* Random bytes and damaged decks: never a crash, errors reported. */
static void test_random_input(void **state)
{
    static const char good[] =
        "TITLE     fuzz\n" MAT IND "ADHESION         2.0\n" LOAD
        "SLIDING          1.0        20         3\n"
        "MESH            0.25\nSOLVER    FULL\nOUTPUT    SNAP         0.5\n"
        "PRONY              1         1\n"
        "SWEEP     V_HAT     LOG        0.1        10         5\nEND\n";
    unsigned long seed = 12345;
    char buf[sizeof good + 64];
    deck_t d;
    int it, j;
    (void)state;
    for (it = 0; it < 20000; it++) {
        size_t n;
        if (it % 2 == 0) {         /* pure random bytes, biased to text */
            n = (size_t)(it % (int)sizeof buf);
            for (j = 0; j < (int)n; j++) {
                seed = seed * 6364136223846793005UL + 1442695040888963407UL;
                if ((seed >> 33) % 4 == 0)
                    buf[j] = (char)((seed >> 40) & 0xff);
                else
                    buf[j] = " 0123456789.-+EDe$\nMATERIALEND"[(seed >> 40) % 30];
            }
        } else {                   /* the good deck with a few bytes changed */
            n = sizeof good - 1;
            memcpy(buf, good, n);
            for (j = 0; j < 3; j++) {
                seed = seed * 6364136223846793005UL + 1442695040888963407UL;
                buf[(seed >> 33) % n] = (char)((seed >> 13) & 0xff);
            }
        }
        assert_true(deck_read_mem("fuzz", buf, n, &d, NULL) >= 0);
        assert_true(deck_ntasks(&d) >= 0);
    }
    assert_int_equal(deck_read_mem("fuzz", NULL, 0, &d, NULL), 1);
}

/* deck_read: a file, a missing file, a directory. */
static void test_read_file(void **state)
{
    char path[] = "/tmp/test_deck_XXXXXX", *msg = NULL;
    size_t len = 0;
    int fd = mkstemp(path), n;
    FILE *f, *err;
    deck_t d;
    (void)state;
    assert_true(fd >= 0);
    f = fdopen(fd, "w");
    assert_non_null(f);
    fputs("TITLE     from a file\r\n" MIN_DECK, f);
    fclose(f);
    assert_int_equal(deck_read(path, &d, stderr), 0);
    assert_string_equal(d.path, path);
    assert_string_equal(d.title, "from a file");
    EQ(d.fn_hat, 0.012);
    unlink(path);

    err = open_memstream(&msg, &len);
    n = deck_read(path, &d, err);
    fclose(err);
    assert_int_equal(n, 1);
    assert_non_null(strstr(msg, ":1: DECK: cannot open the file"));
    free(msg);
    assert_int_equal(deck_read("/tmp", &d, NULL), 1);
    /* an endless file stops at the size limit */
    msg = NULL;
    err = open_memstream(&msg, &len);
    n = deck_read("/dev/zero", &d, err);
    fclose(err);
    assert_int_equal(n, 1);
    assert_non_null(strstr(msg, "larger than 64 MiB"));
    free(msg);
}

/* The echo of d into a malloc'd string. */
static char *echo_text(const deck_t *d)
{
    char *e = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&e, &n);
    assert_non_null(f);
    deck_echo(d, f);
    fclose(f);
    return e;
}

/* A field a SWEEP sets may be left blank on its card (issue 13): the echo
 * leaves it blank and reads back the same, a task sets it; a required
 * field left blank that no SWEEP sets is still an error, once. */
static void test_swept_blank(void **state)
{
    static const struct {
        const char *text;
        int nerr;
        const char *msg;
    } bad[] = {
        /* swept, but another field */
        { MAT IND "LOAD\nSLIDING          1.0        20\n"
          "SWEEP     V_HAT     LIST         1         2\nEND\n", 1,
          "t.deck:3: LOAD: field 1 (FN_HAT) is blank, expected a value (this "
          "field has no default), or a SWEEP FN_HAT card setting it" },
        { MAT IND LOAD "SLIDING                     20\n"
          "SWEEP     STROKE/EPS LIST           10        20\nEND\n", 1,
          "t.deck:4: SLIDING: field 1 (V_HAT) is blank" },
        /* the SWEEP that would set it is wrong: reported there only */
        { MAT IND "LOAD\nSWEEP     FN_HAT    LIST       abc\nEND\n", 1,
          "t.deck:4: SWEEP: field 3 (VALUE) is \"abc\"" },
        { MAT IND "LOAD\nSWEEP     FN_HAT    LOG            -0.01      0.01         3\nEND\n",
          1, "START > 0 for LOG spacing" },
        /* not sweepable: reported on its line */
        { MAT IND "APPROACH\nSWEEP     V_HAT     LIST         1\nEND\n", 1,
          "t.deck:3: APPROACH: field 1 (DMAX/EPS) is blank, expected a value "
          "(this field has no default)\n" },
        /* a misspelled name is no SWEEP of the field */
        { MAT IND "LOAD\nSWEEP     FN_HT     LIST         1\nEND\n", 2,
          "did you mean FN_HAT?" },
    };
    const deck_field *f;
    char t[1024], *e, *e2;
    deck_t d, b2;
    size_t i;
    (void)state;

    /* LOAD blank, FN_HAT swept (the SWEEP before or after the LOAD card) */
    assert_int_equal(rd(MAT IND "LOAD\nSWEEP     FN_HAT    LIST           0.004     0.008\nEND\n",
                        &d), 0);
    assert_int_equal(rd(MAT IND "SWEEP     FN_HAT    LIST           0.004     0.008\nLOAD\nEND\n",
                        &b2), 0);
    assert_same(&d, &b2);
    f = deck_field_find(&d, "FN_HAT");
    assert_non_null(f);
    assert_true(d.swept_blank != 0);
    e = echo_text(&d);
    assert_non_null(strstr(e, "$             FN_HAT\nLOAD\n"));
    assert_int_equal(rd(e, &b2), 0);      /* the echo reads back the same */
    assert_same(&d, &b2);
    free(e);
    assert_int_equal(deck_task(&d, 1), 0);
    EQ(d.fn_hat, 0.008);
    assert_true(d.swept_blank == 0);      /* set: echoed with its value */
    d.nsweep = 0;
    e = echo_text(&d);
    assert_non_null(strstr(e, "\nLOAD           0.008\n"));
    free(e);

    /* SLIDING's V_HAT and STROKE/EPS both blank, both swept; with an
     * APPROACH too, V_HAT is still the sliding speed */
    strcpy(t, MAT IND "APPROACH           1\n");
    card(t, sizeof t, "SLIDING", "", "", "", "", "", "", "-1", NULL);
    card(t, sizeof t, "SWEEP", "V_HAT", "LOG", "0.1", "10", "3", NULL);
    card(t, sizeof t, "SWEEP", "STROKE/EPS", "LIST", "10", "20", NULL);
    card(t, sizeof t, "END", NULL);
    assert_int_equal(rd(t, &d), 0);
    e = echo_text(&d);
    assert_non_null(strstr(e, "\nSLIDING   " B10 B10 "         5         0         0"
                              "      STEP        -1\n"));
    assert_int_equal(rd(e, &b2), 0);
    assert_same(&d, &b2);
    free(e);
    b2 = d;
    assert_int_equal(deck_task(&b2, 5), 0);
    EQ(b2.v_hat, 10);
    EQ(b2.stroke, 20);
    EQ(b2.v_app, 1);
    b2.nsweep = 0;
    e = echo_text(&b2);
    e2 = strstr(e, "\nSLIDING");
    assert_non_null(e2);
    assert_memory_equal(e2, "\nSLIDING           10        20", 31);
    free(e);

    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char *msg = NULL;
        int n = rd_msg(bad[i].text, &d, &msg);
        if (n != bad[i].nerr || nlines(msg) != n || !strstr(msg, bad[i].msg))
            fail_msg("case %d: %d errors, expected %d with \"%s\":\n%s", (int)i, n,
                     bad[i].nerr, bad[i].msg, msg);
        free(msg);
    }
}

/* The schema is well formed: a card's fields together and in order, each
 * (card, name) once, a default inside its range, words for a word field,
 * the fields a SWEEP name may set sharing one range, deck_defaults
 * giving every default. */
static void test_schema_table(void **state)
{
    const deck_field *f = NULL;
    deck_t d;
    int n = 0, k, j;
    (void)state;
    f = deck_fields(&n);
    assert_true(n > 30);
    deck_defaults(&d);
    /* swept_blank has a bit for each field a SWEEP may leave blank */
    for (k = 0, j = 0; k < n; k++)
        if ((f[k].flags & (DECK_F_REQ | DECK_F_SWEEP)) == (DECK_F_REQ | DECK_F_SWEEP)) {
            assert_true(deck_blank_bit(&f[k]) == 1ULL << j);
            j++;
        } else
            assert_true(deck_blank_bit(&f[k]) == 0);
    assert_true(j > 0 && j <= 64);
    for (k = 0; k < n; k++) {
        assert_true(f[k].pos >= 1 && f[k].pos <= 7);
        assert_true(f[k].name[0] && f[k].what[0]);
        for (j = 0; j < k; j++) {
            if (!strcmp(f[j].card, f[k].card)) {
                /* together: nothing of another card since */
                assert_string_equal(f[k - 1].card, f[k].card);
                assert_true(f[k].pos >= f[k - 1].pos);
                if (!strcmp(f[j].name, f[k].name))
                    fail_msg("%s %s twice in the schema", f[k].card, f[k].name);
            }
            if ((f[j].flags & f[k].flags & DECK_F_SWEEP) && !strcmp(f[j].name, f[k].name))
                assert_true(f[j].lo == f[k].lo && f[j].hi == f[k].hi &&
                            f[j].lo_end == f[k].lo_end && f[j].hi_end == f[k].hi_end);
        }
        if (f[k].type == DECK_WORD && strcmp(f[k].name, "NAME") != 0) {
            assert_non_null(f[k].words);
            assert_true(f[k].def >= 0 && f[k].def < f[k].nwords);
        }
        if (f[k].type != DECK_WORD && f[k].off >= 0 && !(f[k].flags & DECK_F_REQ) &&
            f[k].given < 0 && !deck_field_in_range(&f[k], f[k].def))  /* given: blank unused */
            fail_msg("%s %s: default %g outside its range", f[k].card, f[k].name, f[k].def);
        if (f[k].off >= 0)
            EQ(deck_field_get(&d, &f[k]), f[k].def);
        else
            assert_true(isnan(deck_field_get(&d, &f[k])));
    }
}

/* The sweep's access to fields by name, their labels and ranges. */
static void test_schema_access(void **state)
{
    static const struct { const char *card, *name, *range; } rng[] = {
        { "MATERIAL", "E0/EINF", "0 < E0/EINF <= 1" },
        { "MATERIAL", "NU", "-1 < NU < 0.5" },
        { "INDENTER", "R/EPS", "R/EPS > 0" },
        { "ADHESION", "CUTOFF/EPS", "CUTOFF/EPS = 0 (auto) or CUTOFF/EPS > 1.2" },
        { "LOAD", "FN_HAT", "a finite number" },
        { "MESH", "H/EPS", "H/EPS >= 0" },
        { "MESH", "GROWTH", "GROWTH = 0 (auto) or 1 <= GROWTH <= 2" },
        { "SLIDING", "NCYCLES", "an integer NCYCLES >= 0" },
        { "SLIDING", "PROFILE", "STEP or SINE" },
        { "SOLVER", "ETA", "0 < ETA < 1" },
        { "SWEEP", "NAME", "E0/EINF, NU, R/EPS, R, MU_T, DGAMMA, FN_HAT, FN, V_HAT, "
          "STROKE/EPS, V, STROKE or H/EPS" },
        { "SOLID", "EINF", "EINF = 0 (auto) or EINF > 0" },
        { "MOTION", "V", "V > 0" },
    };
    const deck_field *all, *f;
    char buf[160];
    deck_t d;
    int n, k, i;
    (void)state;
    all = deck_fields(&n);
    for (i = 0; i < (int)(sizeof rng / sizeof rng[0]); i++) {
        for (k = 0; k < n && (strcmp(all[k].card, rng[i].card) || strcmp(all[k].name, rng[i].name)); k++)
            ;
        assert_true(k < n);
        deck_field_range(&all[k], buf, sizeof buf);
        assert_string_equal(buf, rng[i].range);
    }

    /* V_HAT is the sliding speed with SLIDING, else the approach speed */
    assert_int_equal(rd(MAT IND "APPROACH           1\n"
                        "SWEEP     V_HAT     LIST         2         3\nEND\n", &d), 0);
    f = deck_field_find(&d, "V_HAT");
    assert_non_null(f);
    assert_string_equal(f->card, "APPROACH");
    deck_field_label(f, buf, sizeof buf);
    assert_string_equal(buf, "V_HAT approach speed, eps/tau");
    EQ(deck_field_get(&d, f), 1);
    deck_field_set(&d, f, 2.5);
    EQ(d.v_app, 2.5);
    assert_null(deck_field_find(&d, "FN_HAT"));   /* no LOAD */
    assert_null(deck_field_find(&d, "DMAX/EPS")); /* not sweepable */
    assert_null(deck_field_find(&d, "v_hat"));
    assert_int_equal(deck_sweep_find(&d, "V_HAT"), 0);
    assert_int_equal(deck_sweep_find(&d, "NU"), -1);
    d.sliding = 1;
    f = deck_field_find(&d, "V_HAT");
    assert_string_equal(f->card, "SLIDING");
    deck_field_label(f, buf, sizeof buf);
    assert_string_equal(buf, "V_HAT sliding speed, eps/tau");
    f = deck_field_find(&d, "NU");
    deck_field_label(f, buf, sizeof buf);
    assert_string_equal(buf, "NU Poisson's ratio");
    deck_field_set(&d, f, 0.3);
    EQ(d.nu, 0.3);
    EQ(deck_field_get(&d, f), 0.3);
    assert_true(isnan(deck_field_get(&d, NULL)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_minimal),
        cmocka_unit_test(test_fortran_numbers),
        cmocka_unit_test(test_integers),
        cmocka_unit_test(test_blank_defaults),
        cmocka_unit_test(test_case),
        cmocka_unit_test(test_comments),
        cmocka_unit_test(test_crlf_and_last_line),
        cmocka_unit_test(test_title),
        cmocka_unit_test(test_repeatable),
        cmocka_unit_test(test_sweep_tasks),
        cmocka_unit_test(test_log_lin_spacing),
        cmocka_unit_test(test_echo_roundtrip),
        cmocka_unit_test(test_echo_layout),
        cmocka_unit_test(test_after_end),
        cmocka_unit_test(test_error_counts),
        cmocka_unit_test(test_free_format),
        cmocka_unit_test(test_suggest),
        cmocka_unit_test(test_long_line),
        cmocka_unit_test(test_too_many_errors),
        cmocka_unit_test(test_random_input),
        cmocka_unit_test(test_read_file),
        cmocka_unit_test(test_schema_table),
        cmocka_unit_test(test_schema_access),
        cmocka_unit_test(test_swept_blank),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
