/* assemble.h: sparse matrices of the catenary (assemble.c): triplets, compressed columns, full-DOF M and K, submatrices. */
#ifndef OLE_ASSEMBLE_H
#define OLE_ASSEMBLE_H
#include "olesim.h"

typedef struct {
    int64_t n, nt, cap;
    int64_t reserve;          /* the first allocation's entries (0: 1024), then doubled */
    int64_t *i, *j;
    double *v;
} ole_triplets;
int ole_trip_add(ole_triplets *t, int64_t i, int64_t j, double v);
void ole_trip_free(ole_triplets *t);
/* CSC with duplicates summed; explicit zeros kept (they reserve the pattern) */
int ole_csc_from_triplets(const ole_triplets *t, ole_csc *A);
/* for every entry of A, its position in B (B's pattern must contain A's); map[A->nnz] */
int ole_csc_map(const ole_csc *A, const ole_csc *B, int64_t *map);
/* full-DOF (2 per node, no constraint) mass and stiffness (M NULL: K and the loads only).  dropper_on[i]: dropper
 * spring i included (NULL: none); support and steady-arm springs always; dynamic != 0:
 * also the lumped masses' own springs to ground (section insulators), which act about
 * the static position and so carry no static load (left out of the statics) */
int ole_assemble_full(const ole_model *m, const unsigned char *dropper_on, int dynamic, ole_csc *K, ole_csc *M,
                      double *f_grav);
/* the row of ole_assemble_full's K with the droppers off at node's displacement, on the free
 * DOFs (m->keep), in ascending full-DOF order as ole_assemble_full's CSC holds it, without the
 * assembly: only the beam elements of the node's wire on either side couple it to other DOFs.
 * Exact where that displacement is fixed (a fixed messenger support); where it is free, its
 * own diagonal entry lacks the springs to ground, steady arms and insulators' springs that
 * ole_assemble_full adds there.  Into dof (free DOF numbers) and val (<= 6 each); returns the count */
int ole_assemble_node_row(const ole_model *m, int node, int *dof, double *val);
/* submatrix on the rows/cols with keep[i] >= 0 (keep = new index) */
int ole_csc_sub(const ole_csc *A, const int *keep, int64_t n_keep, ole_csc *S);

#endif
