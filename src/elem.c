/* elem.c -- Q4 plane strain with optional B-bar (mean dilatation).
 *
 * Strains are kept with four components (xx, yy, zz, xy) so that the
 * B-bar correction, which gives a nonzero ezz = (mean dil - dil)/3, is
 * written the same way as in 3D. */
#include "elem.h"

#include <math.h>
#include <string.h>

/* Shape-function gradients at (xi, eta): dN/dx, dN/dy and det J. */
static double elem_grad(const double xe[4], const double ye[4], double xi,
                        double eta, double dx[4], double dy[4])
{
    static const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
    double dxi[4], deta[4], j11 = 0, j12 = 0, j21 = 0, j22 = 0, det;
    int a;
    for (a = 0; a < 4; a++) {
        dxi[a] = 0.25 * sx[a] * (1 + sy[a] * eta);
        deta[a] = 0.25 * sy[a] * (1 + sx[a] * xi);
        j11 += dxi[a] * xe[a];  j12 += dxi[a] * ye[a];
        j21 += deta[a] * xe[a]; j22 += deta[a] * ye[a];
    }
    det = j11 * j22 - j12 * j21;
    for (a = 0; a < 4; a++) {
        dx[a] = (j22 * dxi[a] - j12 * deta[a]) / det;
        dy[a] = (-j21 * dxi[a] + j11 * deta[a]) / det;
    }
    return det;
}

/* Strain-displacement rows (xx, yy, zz, xy) x 8 at one point; bx, by are
 * the mean gradients used for the dilatation when bbar is set. */
static void elem_strain_rows(const double dx[4], const double dy[4], const double bx[4],
                   const double by[4], int bbar, double b[4][8])
{
    int a;
    memset(b, 0, 4 * 8 * sizeof(double));
    for (a = 0; a < 4; a++) {
        b[0][2 * a] = dx[a];
        b[1][2 * a + 1] = dy[a];
        b[3][2 * a] = dy[a];
        b[3][2 * a + 1] = dx[a];
        if (bbar) {
            double cx = (bx[a] - dx[a]) / 3.0, cy = (by[a] - dy[a]) / 3.0;
            int r;
            for (r = 0; r < 3; r++) {
                b[r][2 * a] += cx;
                b[r][2 * a + 1] += cy;
            }
        }
    }
}

static void elem_lame(double nu, double *lam, double *mu)
{
    *lam = nu / ((1 + nu) * (1 - 2 * nu));
    *mu = 0.5 / (1 + nu);
}

/* Mean gradients over the element (2x2 Gauss, weighted by det J). */
static int elem_mean_gradients(const double xe[4], const double ye[4], double bx[4],
                     double by[4], double *area)
{
    static const double gp = 0.57735026918962576;
    double dx[4], dy[4];
    int q, a;
    *area = 0;
    for (a = 0; a < 4; a++) bx[a] = by[a] = 0;
    for (q = 0; q < 4; q++) {
        double det = elem_grad(xe, ye, (q == 1 || q == 2) ? gp : -gp,
                               q >= 2 ? gp : -gp, dx, dy);
        if (!(det > 0)) return q + 1;
        *area += det;
        for (a = 0; a < 4; a++) { bx[a] += det * dx[a]; by[a] += det * dy[a]; }
    }
    for (a = 0; a < 4; a++) { bx[a] /= *area; by[a] /= *area; }
    return 0;
}

int elem_q4(const double xe[4], const double ye[4], double nu, int bbar,
            double ke[64])
{
    static const double gp = 0.57735026918962576;
    double lam, mu, bx[4], by[4], area, dx[4], dy[4], b[4][8], db[4][8];
    int q, r, i, j, bad;
    elem_lame(nu, &lam, &mu);
    bad = elem_mean_gradients(xe, ye, bx, by, &area);
    if (bad) return bad;
    memset(ke, 0, 64 * sizeof(double));
    for (q = 0; q < 4; q++) {
        double det = elem_grad(xe, ye, (q == 1 || q == 2) ? gp : -gp,
                               q >= 2 ? gp : -gp, dx, dy);
        elem_strain_rows(dx, dy, bx, by, bbar, b);
        for (j = 0; j < 8; j++) {
            double tr = b[0][j] + b[1][j] + b[2][j];
            for (r = 0; r < 3; r++) db[r][j] = lam * tr + 2 * mu * b[r][j];
            db[3][j] = mu * b[3][j];
        }
        for (j = 0; j < 8; j++)
            for (i = 0; i < 8; i++) {
                double s = 0;
                for (r = 0; r < 4; r++) s += b[r][i] * db[r][j];
                ke[i + 8 * j] += det * s;
            }
    }
    return 0;
}

void elem_q4_stress(const double xe[4], const double ye[4], double nu,
                    const double ue[8], double s[4])
{
    double lam, mu, bx[4], by[4], area, dx[4], dy[4], b[4][8], e[4], tr;
    int r, j;
    elem_lame(nu, &lam, &mu);
    if (elem_mean_gradients(xe, ye, bx, by, &area)) { s[0] = s[1] = s[2] = s[3] = NAN; return; }
    elem_grad(xe, ye, 0, 0, dx, dy);
    elem_strain_rows(dx, dy, bx, by, 1, b);
    for (r = 0; r < 4; r++) {
        e[r] = 0;
        for (j = 0; j < 8; j++) e[r] += b[r][j] * ue[j];
    }
    tr = e[0] + e[1] + e[2];
    s[0] = lam * tr + 2 * mu * e[0];
    s[1] = lam * tr + 2 * mu * e[1];
    s[3] = lam * tr + 2 * mu * e[2];
    s[2] = mu * e[3];
}

int elem_assemble(const mesh_t *m, double nu, int bbar, band_t *k)
{
    int ex, ey, a, c, d;
    double ke[64], xe[4], ye[4];
    int dof[8];
    for (ex = 0; ex < m->nnx - 1; ex++)
        for (ey = 0; ey < m->nny - 1; ey++) {
            int ni[4] = {ex, ex + 1, ex + 1, ex}, nj[4] = {ey, ey, ey + 1, ey + 1};
            for (a = 0; a < 4; a++) {
                int nd = mesh_node(m, ni[a], nj[a]);
                xe[a] = m->x[ni[a]];
                ye[a] = m->y[nj[a]];
                dof[2 * a] = 2 * nd;
                dof[2 * a + 1] = 2 * nd + 1;
            }
            if (elem_q4(xe, ye, nu, bbar, ke)) return -1;
            for (a = 0; a < 8; a++)
                for (c = 0; c < 8; c++) {
                    int i = dof[a], j = dof[c];
                    if (i > j || m->fixed[i] || m->fixed[j]) continue;
                    band_add(k, i, j, ke[a + 8 * c]);
                }
        }
    for (d = 0; d < m->ndof; d++)
        if (m->fixed[d]) band_add(k, d, d, 1.0);
    return 0;
}

double elem_q4_energy(const double xe[4], const double ye[4], double nu,
                      const double ue[8])
{
    double lam, mu, bx[4], by[4], area, dx[4], dy[4], b[4][8], e[4], tr;
    int r, j;
    elem_lame(nu, &lam, &mu);
    if (elem_mean_gradients(xe, ye, bx, by, &area)) return NAN;
    elem_grad(xe, ye, 0, 0, dx, dy);
    elem_strain_rows(dx, dy, bx, by, 1, b);
    for (r = 0; r < 4; r++) {
        e[r] = 0;
        for (j = 0; j < 8; j++) e[r] += b[r][j] * ue[j];
    }
    tr = e[0] + e[1] + e[2];
    return lam * tr * tr + 2 * mu * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) +
           mu * e[3] * e[3];
}
