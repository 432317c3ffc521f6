/* rainflow.c: rainflow cycle counting by the three-point method of ASTM
 * E1049-85 (reapproved 2017) clause 5.4.4 (the starting point moves, ranges
 * through it count as half cycles, the residue counts as half cycles), and
 * Palmgren-Miner damage D = sum n_i / N(S_i) with a Basquin S-N curve
 * N = n_ref (s_ref / S)^m (optional knee with a second slope, or a cut-off). */
#include <math.h>
#include "post/rainflow.h"

size_t ole_turning_points(const double *x, size_t n, double *tp)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        double v = x[i];
        if (k > 0 && v == tp[k - 1]) continue;                   /* plateau */
        if (k >= 2 && (tp[k - 1] - tp[k - 2]) * (v - tp[k - 1]) > 0) {
            tp[k - 1] = v;                                        /* same direction: not a reversal */
            continue;
        }
        tp[k++] = v;
    }
    return k;
}

static ole_cycle cycle(double a, double b, double count)
{
    return (ole_cycle){ fabs(a - b), 0.5 * (a + b), count };
}

size_t ole_rainflow(const double *tp, size_t n, double *st, ole_cycle *out)
{
    size_t top = 0, nc = 0, start = 0;    /* st[start]: the starting point S */
    for (size_t i = 0; i < n; i++) {
        st[top++] = tp[i];
        while (top - start >= 3) {
            double X = fabs(st[top - 1] - st[top - 2]), Y = fabs(st[top - 2] - st[top - 3]);
            if (X < Y) break;
            if (top - 3 == start) {       /* Y contains S: half cycle, S moves to Y's second point */
                out[nc++] = cycle(st[top - 3], st[top - 2], 0.5);
                start++;
            } else {                      /* full cycle: Y's peak and valley discarded */
                out[nc++] = cycle(st[top - 3], st[top - 2], 1.0);
                st[top - 3] = st[top - 1];
                top -= 2;
            }
        }
    }
    for (size_t j = start; j + 1 < top; j++) out[nc++] = cycle(st[j], st[j + 1], 0.5);
    return nc;
}

double ole_sn_cycles(const ole_sn_curve *c, double S)
{
    if (!(S > 0)) return INFINITY;
    if (c->knee > 0 && S < c->knee) {
        if (!(c->slope2 > 0)) return INFINITY;
        double nk = c->n_ref * pow(c->s_ref / c->knee, c->slope);
        return nk * pow(c->knee / S, c->slope2);
    }
    return c->n_ref * pow(c->s_ref / S, c->slope);
}

double ole_miner_damage(const ole_sn_curve *c, const ole_cycle *cy, size_t n)
{
    double D = 0;
    for (size_t i = 0; i < n; i++) D += cy[i].count / ole_sn_cycles(c, cy[i].range);
    return D;
}
