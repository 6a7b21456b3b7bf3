/* lj.h -- Lennard-Jones traction-gap law in the Derjaguin approximation.
 *
 * Units: gap g in eps, pressure in E0*, dg = dgamma / (E0* eps).
 *   p(g)   = (8 dg / 3) (g^-9 - g^-3)      compressive positive
 *   phi(g) = (8 dg / 3) (g^-8/8 - g^-2/2)  p = -dphi/dg, phi(1) = -dg
 * p has its tensile peak -sigma_max = -16 dg / (9 sqrt 3) at g = 3^(1/6).
 *
 * The code's law is p times a smooth step S(g) that falls from 1 at
 * 0.8 gc (LJ_TAPER_START) to 0 at the cutoff gc (S = 1 - 3t^2 + 2t^3): p
 * and dp/dg are continuous, and a node beyond gc carries exactly nothing,
 * so the solution does not depend on which nodes the solver happens to
 * include.
 */
#ifndef RECIP_LJ_H
#define RECIP_LJ_H

/* The taper S starts at this fraction of the cutoff. */
#define LJ_TAPER_START 0.8

/* p(g) for dg = dgamma at the gap g > 0 with the cutoff gc and, if dp is
 * not NULL, dp/dg. */
double lj_p(double dgamma, double gap, double cutoff, double *dp);

/* The part of the untapered law that the cutoff drops at the gap g > 0:
 * p_LJ(g) - lj_p(g), 0 below the taper (the tail, negative). */
double lj_tail(double dgamma, double gap, double cutoff);

/* The tail's force per length beyond a surface point at distance x0 > 0
 * from the axis, where the gap is taken as the indenter's own, g = 1 +
 * x^2/(2R) - delta (the far surface barely moves): the integral of
 * p_LJ over x > x0, its g^-3 term (g^-9 is below 1e-12 of it there). */
double lj_tail_far(double dgamma, double r, double delta, double x0);

/* Interface energy per area phi(g) of the untapered law. */
double lj_phi(double dgamma, double gap);

/* Interface energy per area of the code's law, the integral of p from
 * the gap g > 0 to the cutoff gc (0 beyond it): -dU/dg = lj_p. */
double lj_energy(double dgamma, double gap, double cutoff);

#endif
