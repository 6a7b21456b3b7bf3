/* elem.h -- bilinear plane-strain quadrilateral, unit Young's modulus. */
#ifndef RECIP_ELEM_H
#define RECIP_ELEM_H

#include "band.h"
#include "mesh.h"

/* ke = stiffness of the 4-node quad (nodes counter-clockwise, coordinates
 * xe, ye) for E = 1 and Poisson's ratio nu, 2x2 Gauss; bbar = 1 replaces
 * the dilatation by its element mean (Hughes' B-bar), which keeps
 * nu -> 0.5 from locking.  Dofs ordered ux1 uy1 ux2 uy2 ...; ke is 8x8
 * column-major.  Returns 0, or the Gauss point (1-4) whose Jacobian is
 * not positive. */
int elem_q4(const double xe[4], const double ye[4], double nu, int bbar,
            double ke[64]);

/* Stress (sxx, syy, sxy, szz) at the centre of the quad for unit E from
 * its nodal displacements ue[8]; with B-bar the dilatation is the mean. */
void elem_q4_stress(const double xe[4], const double ye[4], double nu,
                    const double ue[8], double s[4]);

/* eps : C1 : eps at the centre of the quad (twice the strain energy
 * density for unit E) from nodal displacements ue[8], B-bar dilatation. */
double elem_q4_energy(const double xe[4], const double ye[4], double nu,
                      const double ue[8]);

/* Assemble K1 (unit modulus) of mesh m into symmetric band k (n = ndof,
 * kd = m->kd), which holds zeros (as band_alloc leaves it: its pages are
 * first touched here); constrained dofs get a unit diagonal and no
 * coupling.
 * Returns 0, or -1 if an element is inverted. */
int elem_assemble(const mesh_t *m, double nu, int bbar, band_t *k);

#endif
