/* random_geometry.h: a catenary's random geometry realized in its compiled model
 * (random_geometry.c), in the order ole_model_compile calls them, and where the statics read it. */
#ifndef OLE_RANDOM_GEOMETRY_H
#define OLE_RANDOM_GEOMETRY_H
#include "olesim.h"

/* m->rg from m->desc.random_geometry (nothing when it is off) and the dropper-position errors
 * applied to the model's copy of the spans' dropper positions (so the mesh has its nodes there) */
int ole_rgeom_before_mesh(ole_model *m, char *err, size_t errlen);
/* the dropper-length and support-height errors, the height-error profile */
int ole_rgeom_after_mesh(ole_model *m, char *err, size_t errlen);
/* the profile's height error at x (m, up +; 0 without one), and its share in the design (apply: design)
 * or in the installation (apply: construction) */
double ole_rgeom_height_m(const ole_model *m, double x_m);
double ole_rgeom_design_m(const ole_model *m, double x_m);
double ole_rgeom_installed_m(const ole_model *m, double x_m);
/* mast s's support height error (m) */
double ole_rgeom_mast_dh_m(const ole_model *m, int s);
/* after the design stage (m->y_static holding its shape): each dropper as installed: its length error,
 * the construction profile at it, and its position error (the dropper was made for its nominal place:
 * minus (messenger slope - contact-wire slope) x the shift, to first order) */
int ole_rgeom_install_droppers(ole_model *m, char *err, size_t errlen);
/* the running-surface offset: the profile minus its linear interpolation between the held points */
int ole_rgeom_surface(ole_model *m, char *err, size_t errlen);
/* it at x (only when m->rg && m->rg->surf_m) */
double ole_rgeom_surface_m(const ole_model *m, double x_m);
void ole_rgeom_free(ole_rgeom *g);
#endif
