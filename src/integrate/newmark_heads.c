/* newmark_heads.c: pantograph heads moved from outside in the Newmark step (newmark.h,
 * ole_nm_heads; the step API, step.c).  In the step's condensed system (integrate_newmark.c)
 * a pantograph's rows are its mass chain's Newmark rows; a head moved from outside has instead
 *   dz - c sum_k l_k = z_m - c F - z1          (c = compliance, m/N; MOTION: c = 0)
 * its end-of-step displacement z1 + dz an outside model's affine response to the end-of-step
 * contact force F - sum_k l_k (l_k the condensed system's unknowns on each catenary, the contact
 * force's decrements: l = c_kp (N du - dz_head)), solved with the wire's
 * flexibility in the same pass: no lag between the outside model and the catenary.  A force-given
 * head (FORCE) keeps dz = 0: its contact carries the given force, not the penalty law's. */
#include <string.h>
#include "integrate/newmark.h"

static int outside(const ole_nm_heads *h, int p) { return h->mode[p] != OLE_HEAD_CHAIN; }

void ole_nm_heads_state(const ole_nm_heads *h, const ole_system *s, int predict, double *z, double *za)
{
    int P = s->P;
    for (int p = 0; p < s->np; p++) {
        if (!outside(h, p)) continue;
        int a = s->zoff[p], end = p + 1 < s->np ? s->zoff[p + 1] : P;
        for (int i = a; i < end; i++) {
            z[i] = i > a ? 0.0 : predict ? h->z_pred[p] : z[i];
            z[P + i] = i > a ? 0.0 : h->zd_m_s[p];
            za[i] = 0.0;
        }
    }
}

void ole_nm_heads_rows(const ole_nm_heads *h, const ole_system *s, int nct, const int *ct_panto, int nq, const double *fc,
                       const double *z, double *D, double *db)
{
    int np = s->np, P = s->P, o = nct;
    for (int p = 0; p < np; p++) {
        if (!outside(h, p)) continue;
        int a = s->zoff[p], end = p + 1 < np ? s->zoff[p + 1] : P;
        for (int i = a; i < end; i++) {          /* the chain's rows: dz = 0 */
            memset(D + (size_t)(o + i) * nq, 0, sizeof(double) * (size_t)nq);
            D[(size_t)(o + i) * nq + o + i] = 1.0;
            db[o + i] = 0.0;
        }
        if (h->mode[p] == OLE_HEAD_FORCE) continue;
        double c = h->mode[p] == OLE_HEAD_COMPLIANT ? h->compliance_m_N[p] : 0.0;
        for (int k = 0; k < nct; k++) if (ct_panto[k] == p) D[(size_t)(o + a) * nq + k] = -c;   /* l_k: the force's decrement */
        db[o + a] = h->z_m[p] - c * fc[p] - z[a];
    }
}
