/* base_motion.h: a pantograph's base (car-body roof) height and velocity over the run's time
 * (base_motion.c), built from its ole_base_def: a table over time or over the pantograph's
 * position, or a realization of a PSD over its position (numeric/random.c, stream
 * OLE_STREAM_BASE + p).  Between points a cubic Hermite curve (Catmull-Rom slopes for a table,
 * the profile's own derivative for a PSD), so height and velocity are continuous; before the
 * first and after the last point the base holds the end height. */
#ifndef OLE_BASE_MOTION_H
#define OLE_BASE_MOTION_H
#include "olesim.h"

typedef struct ole_base_motion {
    int on;                   /* 0: the base stands still */
    int over_position;        /* 1: s = x0 + v t (m); 0: s = t (s) */
    double x0_m, v_m_s;       /* the pantograph's chainage at t = 0, the speed */
    int64_t n;
    double s0, ds;            /* ds > 0: uniform points s0 + k ds; 0: the points s[] */
    double *s, *z, *dz;       /* n: abscissae (NULL when uniform), height (m), dz/ds */
} ole_base_motion;

/* pantograph p's base motion (b->kind NONE: off) for a run at v_m_s whose pantograph starts at
 * chainage x0_m and travels travel_m */
int ole_base_build(const ole_base_def *b, int p, double x0_m, double v_m_s, double travel_m, ole_base_motion *out,
                   char *err, size_t errlen);
void ole_base_free(ole_base_motion *b);
/* height (m) and velocity (m/s) at time t */
void ole_base_eval(const ole_base_motion *b, double t, double *z, double *zd);

#endif
