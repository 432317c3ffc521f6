/* route_output.h: what a route run writes (route_output.c): the overlaps' figures and the route's
 * spans, computed from ole_route_results when the outputs are written. */
#ifndef OLE_ROUTE_OUTPUT_H
#define OLE_ROUTE_OUTPUT_H
#include <stdio.h>
#include "olesim.h"
#include "post/spans.h"

/* one pantograph's passage through the overlap where section sec - 1 (leaving) and sec (arriving)
 * hang together: chainage [sec[sec].x0_m, sec[sec - 1].x0_m + sec[sec - 1].length_m] */
typedef struct {
    int sec;                   /* the arriving section */
    int panto;
    double x0_m, x1_m;
    size_t n;                  /* the pantograph's samples with x in [x0, x1] (0: never there; the rest NAN) */
    double mean_N, max_N, min_N;          /* the filtered total force there */
    double raw_max_N, raw_min_N;          /* the unfiltered total force there */
    double jump_max_N, jump_x_m;          /* largest |F(k+1) - F(k)| of the unfiltered total force, both samples
                                             there, and the chainage of sample k */
    double jump_ref_N;                    /* the same outside the overlap, from the leaving section's first mast to
                                             the arriving section's last (what the wires do away from the switch) */
    double double_s, double_m;            /* samples with both wires' force > 0: their time (count / sample_hz)
                                             and the travel over them (each sample's step to the next) */
    double cross_x_m;                     /* handover: the first sample where the arriving wire carries at least
                                             the leaving wire's force (and some force); NAN: none */
    double share_leaving, share_arriving; /* each wire's force / the total at the handover */
} ole_route_overlap;

/* one entry per (overlap of positive length, pantograph), overlaps in chainage order; *out malloc'ed */
int ole_route_overlaps(const ole_route *rt, const ole_route_results *r, ole_route_overlap **out, int *n);
/* spans between consecutive route masts wholly inside simulation.window_m (ole_span_stats_of), each with
 * the section whose own_m holds its middle; *out malloc'ed */
int ole_route_span_stats(const ole_route *rt, const ole_route_results *r, ole_span_stat **out, int *n);
/* the section whose own_m holds chainage x (the last whose own_m starts at or before x; 0 before the first) */
int ole_route_section_at(const ole_route *rt, double x_m);
/* the most unknowns integrated at once, from the sections' t_on / t_off and the writer's counts (-1: unknown,
 * a section integrated without the writer's count) */
long ole_route_unknowns_max(const ole_route *rt, const ole_route_results *r, const ole_route_writer *w);

#endif
