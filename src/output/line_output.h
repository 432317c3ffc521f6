/* line_output.h: outputs of the forces in the line, stresses and damage (line_output.c). */
#ifndef OLE_LINE_OUTPUT_H
#define OLE_LINE_OUTPUT_H
#include <stdio.h>
#include "olesim.h"

int ole_write_droppers_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);
int ole_write_support_forces_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);
int ole_write_line_forces_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);
/* contact-wire stress (needs the section: fatigue.contact_wire) */
int ole_has_stress(const ole_model *m);
int ole_write_cw_stress_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);
/* 1 when the model has stitch wires and their section (fatigue.stitch_wire); stitch_stress.csv */
int ole_has_stitch_stress(const ole_model *m, const ole_results *r);
int ole_write_stitch_stress_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);
/* Miner damage per passage of live dropper d / stress location i (NAN: no S-N curve in the model) */
double ole_dropper_damage(const ole_model *m, const ole_results *r, int d);
double ole_cw_damage(const ole_model *m, const ole_results *r, int i);
/* Miner damage of x[0..n) scaled by scale, on curve sn (NAN: no curve, or out of memory) */
double ole_damage_of(const ole_sn_def *sn, const double *x, size_t n, double scale);
/* pantograph p's passage over position x: the samples [k0, k1) at which p is the pantograph
 * nearest to x (ties to the lower index; pantographs keep their spacing, so one interval) */
void ole_passage_samples(const ole_results *r, double x, int p, size_t *k0, size_t *k1);
/* Miner damage of dropper d / stress location i over pantograph p's passage (NAN: no S-N curve) */
double ole_dropper_damage_passage(const ole_model *m, const ole_results *r, int d, int p);
double ole_cw_damage_passage(const ole_model *m, const ole_results *r, int i, int p);
int ole_write_damage_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);
/* the headline keys of summary.json (each line ends with a comma): droppers, stress locations and
 * wear bins inside the window; contact losses of the whole run */
void ole_line_summary_json(const ole_model *m, const ole_results *r, FILE *f);

#endif
