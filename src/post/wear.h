/* wear.h: a relative wear index of the contact wire along the line (wear.c). */
#ifndef OLE_WEAR_H
#define OLE_WEAR_H
#include <stdio.h>
#include "olesim.h"

/* the bin width (m): wear.bin_m, 0.5 when not given */
double ole_wear_bin_m(const ole_desc *d);
/* number of position bins of desc.wear_bin_m over the line */
int ole_wear_nbins(const ole_model *m);
/* per bin b ([b w, (b + 1) w) from x = 0): mechanical (Archard) and electrical (arcing) terms */
void ole_wear_compute(const ole_model *m, const ole_results *r, double *mech, double *elec, int nbins);
/* wear.csv (a writer of output.c); the largest total index over the bins centred in the window, and that centre */
int ole_write_wear_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);
double ole_wear_max(const ole_model *m, const ole_results *r, double *x_m);

#endif
