/* limits.c: the size of a model and of a run, known from the description
 * before anything is built, and the machine's memory, so that a model or a
 * run too large for the machine is refused with a message before it starts
 * instead of being killed part way (issue 7).  The byte counts are rough
 * upper estimates of the peak, calibrated with /usr/bin/time (peak RSS) on
 * the reference model with 10, 50 and 200 spans (see the constants), and
 * used for nothing but this check. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include "olesim.h"

/* bytes per FE node while compiling (triplets of K and M, their CSC forms,
 * the static systems and their KLU factors, the kept M, K, C): measured peak
 * RSS 1.6-1.7 kB per node (15 MB at 4800 nodes, 163 MB at 96000), taken as 3 kB */
#define COMPILE_B_PER_NODE 3000.0
/* bytes per catenary DOF (2 a node) during a run: the Jacobian of the state
 * (DOFs and velocities), its KLU factors, IDA's vectors; measured 1.0 kB
 * (48 MB more than compiling alone at 48000 DOFs), taken as 2 kB */
#define RUN_B_PER_DOF 2000.0
/* Jacobian entries per pantograph and contact-wire node (head couplings) */
#define RUN_B_PER_PANTO_NODE 64.0

/* number of nodes the mesh will have (both wires), as mesh.c counts them:
 * key points at the masts and droppers (and lumped masses), intervals cut
 * into elements no longer than element_max_m */
double ole_desc_mesh_nodes(const ole_desc *d)
{
    double h = d->element_max_m, per_wire = 1.0;
    if (!(h > 0) || d->n_spans < 1) return HUGE_VAL;
    for (int s = 0; s < d->n_spans; s++) {
        const ole_span_def *sp = &d->spans[s];
        double x0 = 0.0;
        for (int k = 0; k <= sp->n_droppers; k++) {
            double x1 = k < sp->n_droppers ? sp->dropper_x_m[k] : sp->length_m;
            double ne = ceil((x1 - x0) / h - 1e-9);
            per_wire += ne < 1 ? 1 : ne;
            x0 = x1;
        }
    }
    return 2.0 * per_wire + d->n_masses;
}

/* output samples of a run at speed_kmh (leading pantograph from start_x_m to end_x_m) */
static double run_samples(const ole_desc *d, double speed_kmh)
{
    double end = isnan(d->end_x_m) ? ole_desc_line_length(d) : d->end_x_m;
    return floor((end - d->start_x_m) / (speed_kmh / 3.6) * d->sample_hz) + 1;
}

double ole_memory_estimate(const ole_desc *d, double speed_kmh)
{
    double nodes = ole_desc_mesh_nodes(d), bytes = 64e6 + COMPILE_B_PER_NODE * nodes;   /* + code, libraries */
    if (!(speed_kmh > 0)) return bytes;
    int P = 0;
    for (int p = 0; p < d->n_panto; p++) P += d->panto[p].n_masses;
    double dofs = 2.0 * nodes + P;                    /* 2 DOFs per node, pantograph masses */
    bytes += RUN_B_PER_DOF * dofs + RUN_B_PER_PANTO_NODE * d->n_panto * nodes;
    /* results: time, per pantograph x, force, filtered force, head, wire; uplift at every mast;
     * the filter's work arrays (two record lengths); the event log; the line forces */
    double ns = run_samples(d, speed_kmh), np = d->n_panto > 0 ? d->n_panto : 1;
    double nd = 0;                                    /* line forces (line_forces.c): every dropper's tension and
                                                         contact-wire curvature, every mast's support and arm force */
    for (int s = 0; s < d->n_spans; s++) nd += d->spans[s].n_droppers;
    bytes += 8.0 * ns * (1 + 5 * np + (d->n_spans + 1) + 3 + 2 * nd + 3 * (d->n_spans + 1));
    return bytes;
}

double ole_machine_memory_bytes(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? (double)pages * (double)size : HUGE_VAL;
}

int ole_check_memory(const ole_desc *d, double speed_kmh, char *err, size_t errlen)
{
    double need = ole_memory_estimate(d, speed_kmh), have = ole_machine_memory_bytes();
    if (need <= have) return OLE_OK;
    double nodes = ole_desc_mesh_nodes(d);
    if (speed_kmh > 0)
        snprintf(err, errlen, "the run would need about %.3g GB of memory, the machine has %.3g GB: "
                 "%.3g mesh nodes, %.3g output samples (fewer spans, a longer simulation.element_max_m, "
                 "a lower simulation.sample_hz or a shorter simulation.end_x_m)",
                 need / 1e9, have / 1e9, nodes, run_samples(d, speed_kmh));
    else
        snprintf(err, errlen, "the model would need about %.3g GB of memory, the machine has %.3g GB: "
                 "%.3g mesh nodes (fewer spans or a longer simulation.element_max_m)", need / 1e9, have / 1e9, nodes);
    return OLE_EINPUT;
}
