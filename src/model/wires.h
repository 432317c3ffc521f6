/* wires.h: the compiled model's wires and droppers from the description (wires.c): the contact
 * wire(s), the messenger, an auxiliary messenger and a stitch wire at each support it hangs at;
 * span droppers, stitch droppers and hangers, each joining a lower and an upper wire. */
#ifndef OLE_WIRES_H
#define OLE_WIRES_H
#include "olesim.h"

/* m->wires, m->n_wires, m->n_cw, m->wire_msg from m->desc (OLE_EINPUT: a stitch wire that does not fit) */
int ole_wires_build(ole_model *m, char *err, size_t errlen);
/* m->droppers (sorted by x) with their wires, kinds and definitions; nodes not yet set */
int ole_droppers_list(ole_model *m, char *err, size_t errlen);
/* the model wire of the description's wire `def` (ole_mass_def.wire) at x (a stitch wire: the one whose
 * extent holds x); -1 none */
int ole_wire_of_def(const ole_model *m, int def, double x_m);
/* the designed sag below the chord at x of span s: the span's pre-sag table, linear between the droppers
 * and 0 at the masts (exactly presag_m[k] at dropper k), or its parabola */
double ole_span_presag_m(const ole_span_def *sp, double x_in_span_m);
/* the definition of the span droppers (the description's dropper_* and clamp_* fields) */
ole_dropper_def ole_span_dropper_def(const ole_desc *d);
/* a wire's role as a word ("contact", "messenger", "stitch", "auxiliary") */
const char *ole_role_name(int role);
/* "dropper_S_K", "stitch_M_K" or "hanger_S_K" (S span, M mast, K number, from 1) */
void ole_dropper_label(const ole_model *m, int i, char *buf, size_t n);
/* a dropper's kind as a word ("dropper", "stitch", "hanger") */
const char *ole_dropper_kind_name(int kind);

#endif
