/* static.h: static equilibrium of the catenary: design stage (dropper lengths) and actual stage (static.c). */
#ifndef OLE_STATIC_H
#define OLE_STATIC_H
#include "olesim.h"

/* fills m->y_static, the dropper lengths and forces, support and steady-arm reactions */
int ole_static_solve(ole_model *m, char *err, size_t errlen);

#endif
