/* rainflow.h: rainflow cycle counting (ASTM E1049-85 (2017) clause 5.4.4) and
 * Palmgren-Miner damage with a Basquin S-N curve (rainflow.c).  The caller
 * provides every buffer: nothing here allocates. */
#ifndef OLE_RAINFLOW_H
#define OLE_RAINFLOW_H
#include <stddef.h>

typedef struct { double range, mean, count; } ole_cycle;   /* count 1 = full cycle, 0.5 = half */

/* the peaks and valleys of x[0..n) (first and last point kept, plateaus and
 * non-reversals dropped) into tp (capacity n, may be x); returns their number */
size_t ole_turning_points(const double *x, size_t n, double *tp);
/* rainflow of the reversal sequence tp[0..n) (ole_turning_points' output):
 * cycles in the order they close, the residue last as half cycles; stack: n
 * doubles of work; out: room for n cycles (at most n - 1 are written); returns the count */
size_t ole_rainflow(const double *tp, size_t n, double *stack, ole_cycle *out);

/* Basquin S-N curve: N(S) = n_ref (s_ref / S)^slope for S >= knee; below the
 * knee N = N(knee) (knee / S)^slope2, or no damage when slope2 <= 0 (cut-off).
 * knee <= 0: one slope everywhere */
typedef struct { double s_ref, n_ref, slope, knee, slope2; } ole_sn_curve;
/* cycles to failure at range S (INFINITY: below the cut-off, or S = 0) */
double ole_sn_cycles(const ole_sn_curve *c, double range);
/* Palmgren-Miner: sum of count / N(range) */
double ole_miner_damage(const ole_sn_curve *c, const ole_cycle *cy, size_t n);

#endif
