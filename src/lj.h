/* lj.h -- Lennard-Jones traction-gap law in the Derjaguin approximation.
 *
 * Units: gap g in eps, pressure in E0*, dg = dgamma / (E0* eps).
 *   p(g)   = (8 dg / 3) (g^-9 - g^-3)      compressive positive
 *   phi(g) = (8 dg / 3) (g^-8/8 - g^-2/2)  p = -dphi/dg, phi(1) = -dg
 * p has its tensile peak -sigma_max = -16 dg / (9 sqrt 3) at g = 3^(1/6).
 *
 * The code's law is p times a smooth step S(g) that falls from 1 at
 * 0.8 gc to 0 at the cutoff gc (S = 1 - 3t^2 + 2t^3): p and dp/dg are
 * continuous, and a node beyond gc carries exactly nothing, so the
 * solution does not depend on which nodes the solver happens to include.
 */
#ifndef RECIP_LJ_H
#define RECIP_LJ_H

/* p(g) with the cutoff gc and, if dp is not NULL, dp/dg.  g > 0. */
double lj_p(double dg, double g, double gc, double *dp);

/* Interface energy per area phi(g) of the untapered law. */
double lj_phi(double dg, double g);

/* Interface energy per area of the code's law, the integral of p from g
 * to the cutoff gc (0 beyond it): -dU/dg = lj_p.  g > 0. */
double lj_energy(double dg, double g, double gc);

#endif
