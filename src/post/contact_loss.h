/* contact_loss.h: losses of contact as episodes (contact_loss.c): each from its located
 * contact_loss event to the pantograph's next contact_restore, their summary and their file. */
#ifndef OLE_CONTACT_LOSS_H
#define OLE_CONTACT_LOSS_H
#include <stdio.h>
#include "olesim.h"

/* one loss of contact: pantograph, start / end time and position (end at the run's end,
 * x1 NAN, open = 1 when it is not restored) */
typedef struct { int panto; double t0_s, t1_s, x0_m, x1_m; int open; } ole_loss;
typedef struct {
    int episodes;            /* every pantograph's, over the whole run */
    double total_s, longest_s;
    double window_pct;       /* share of the window's length the leading pantograph runs without contact */
} ole_loss_summary;
/* the next loss episode after log position *pos (0 to start); 0 when there is none */
int ole_loss_next(const ole_results *r, size_t *pos, ole_loss *ep);
void ole_contact_loss_summary(const ole_model *m, const ole_results *r, ole_loss_summary *s);

int ole_write_contact_losses_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);

#endif
