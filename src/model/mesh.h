/* mesh.h: nodes, droppers, masts and DOF numbering of the compiled model (mesh.c); Hermite shape functions. */
#ifndef OLE_MESH_H
#define OLE_MESH_H
#include "olesim.h"

int ole_mesh_build(ole_model *m, char *err, size_t errlen);
/* node index on a wire at x (exact key point), -1 if none */
int ole_mesh_find_node(const ole_model *m, int wire, double x_m);
/* first and one-past-last node index of a wire */
void ole_mesh_wire_range(const ole_model *m, int wire, int *first, int *end);
/* Hermite cubic shape functions on [0, h] at s: N[4] for (u_i, r_i, u_j, r_j) */
void ole_hermite(double s, double h, double N[4]);

#endif
