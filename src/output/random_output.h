/* random_output.h: what a run's outputs say of its random inputs (random_output.c): summary.json's
 * random_geometry and base_excitation, and irregularity.csv (the realized height-error profile). */
#ifndef OLE_RANDOM_OUTPUT_H
#define OLE_RANDOM_OUTPUT_H
#include <stdio.h>
#include "olesim.h"

/* `  "random_geometry": {...},` and `  "base_excitation": [...],` lines, each only when the model has it */
void ole_random_summary_json(const ole_model *m, FILE *f);
/* 1 when the model has a realized height-error profile (irregularity.csv is written) */
int ole_has_irregularity_profile(const ole_model *m);
/* x_m,height_mm at the profile's points */
int ole_write_irregularity_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);
#endif
