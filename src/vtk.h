/* vtk.h -- field output of the substrate for ParaView (VTK legacy format,
 * rectilinear grid). */
#ifndef RECIP_VTK_H
#define RECIP_VTK_H

#include "model.h"

/* Write DIR/NAME: the mesh, the displacement u (point vectors, eps), the
 * stress of the total field v = E0 u + sum_k w_k (cell tensors, E0*: the
 * stress is C1 B v), and the dissipation density
 * sum_k (B w_k):C1:(B w_k) / (dE_k tau_k) (cell scalars, E0* per tau), with
 * w = narm arm vectors of length ndof (may be NULL, narm = 0).  t is the
 * time t/tau, c the axis (field data).  Returns 0 or -1. */
int vtk_write(const model_t *m, const char *dir, const char *name,
              const double *u, const double *v, const double *w, int narm,
              const double *de, const double *tau, double t, double c);

/* DIR/fields.pvd, a ParaView collection of the field files
 * DIR/field-NNNNNN.vtk of the steps step[0..n-1] that exist, in time
 * order, each with its time t/tau (timestep) and the indenter's axis c/eps
 * (attribute position_eps), read back from the file's own header: it is
 * right after a --restart too.  Returns 0 or -1. */
int vtk_collection(const char *dir, const double *step, int n);

#endif
