/* stress.h: wire curvature from the Hermite elements and the longitudinal stress
 * sigma = T/A + E c kappa at the contact wire's dropper clamps and steady arms (stress.c). */
#ifndef OLE_STRESS_H
#define OLE_STRESS_H
#include "olesim.h"

/* w'' at node i of its wire: the mean of the second derivatives of the Hermite
 * elements on either side (one side at a wire's end).  From the free-DOF vector u
 * (displacement from static; u NULL: from the static heights and slopes y_static) */
double ole_node_curvature(const ole_model *m, int node, const double *u);
/* the same from the tensioned beam's exact element solution through the element's end
 * values (EI w'''' - T w'' = -q; q the wire's weight for the static state, 0 for u):
 * resolves the bending boundary layer lambda = sqrt(EI / T) at a point load on elements
 * longer than lambda.  What the outputs use; falls back to the above without EI or T */
double ole_node_curvature_recovered(const ole_model *m, int node, const double *u);
/* the same with upward point loads load_N[l] (N) at load_x[l] (m) on the node's wire (the
 * contact forces): a load on an adjacent element enters through its own exact solution */
double ole_node_curvature_loaded(const ole_model *m, int node, const double *u, const double *load_x,
                                 const double *load_N, int n_loads);
/* the contact-wire nodes where the stress is recorded: the clamp of every live dropper on the contact
 * wire in model order, then every inner mast's steady arm; into nodes and what (either NULL: count; what:
 * the dropper's index in m->droppers, or -1 - mast for a steady arm); returns the count */
int ole_stress_nodes(const ole_model *m, int *nodes, int *what);
/* the stitch wires' nodes where their stress is recorded: each stitch wire's clamps on the messenger, its
 * droppers' clamps and its node at the support, wire by wire along it; what: OLE_SLOC_* */
enum { OLE_SLOC_CLAMP = 0, OLE_SLOC_DROPPER, OLE_SLOC_SUPPORT };
int ole_stitch_stress_nodes(const ole_model *m, int *nodes, int *what);
/* the free DOFs ole_node_curvature reads at node i (u and r of it and its two neighbours); returns the count (<= 6) */
int ole_curvature_dofs(const ole_model *m, int node, int *dofs);
/* ole_node_curvature_loaded is linear in u and in the loads:
 *   ole_node_curvature_loaded(m, i, u, loads) = sum_c coef[c] u[dofs[c]] + ole_node_curvature_of_loads(m, i, loads)
 * (to rounding).  The loads' part (u = 0; exactly 0 when no load lies on an element at node i): */
double ole_node_curvature_of_loads(const ole_model *m, int node, const double *load_x, const double *load_N, int n_loads);
/* 1 when a load (N != 0) lies on one of the two elements at the node (else its loads' part is exactly 0) */
int ole_node_loaded(const ole_model *m, int node, const double *load_x, const double *load_N, int n_loads);
/* the coefficients of u (dofs, coef: <= 6 each; scratch: n_dof zeros, left zero); returns their count.
 * A reduced model recovers sum_c coef[c] u[dofs[c]] as one row of its basis (modal_system.c) */
int ole_curvature_functional(const ole_model *m, int node, double *scratch, int *dofs, double *coef);

#endif
