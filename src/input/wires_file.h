/* wires_file.h: the model file's catenary.wires list (wires_file.c): a catenary of any number of
 * wires (messenger, contact, stitch, auxiliary) instead of contact_wire / messenger_wire. */
#ifndef OLE_WIRES_FILE_H
#define OLE_WIRES_FILE_H
#include "olesim.h"
#include "input/fields.h"

#define MF_WIRE_ITEM_NKEYS 15
#define MF_WIRE_DROPPER_NKEYS 5
extern const char *const mf_wire_item_keys[MF_WIRE_ITEM_NKEYS + 1];      /* catenary.wires[] */
extern const char *const mf_wire_dropper_keys[MF_WIRE_DROPPER_NKEYS + 1]; /* catenary.wires[].droppers, .hangers */

/* tension_N, mass_kg_m and EI_Nm2 (or youngs_modulus_Pa and area_m2) of the wire mapping m at path f */
int mf_wire_props(const mf_ctx *c, const ole_ynode *m, const char *f, ole_wire_def *w);
/* catenary.wires (after the spans): the contact wire, the messenger and the extra wires into d;
 * 0 and nothing done when absent (*given = 0: contact_wire and messenger_wire are read instead) */
int mf_wires(const mf_ctx *c, const ole_ynode *cat, const char *pf, ole_desc *d, int *given);
/* after catenary.droppers: the stitch droppers' and hangers' defaults (the catenary's droppers), and the
 * spans' hangers_m checked against the wires */
int mf_wires_finish(const mf_ctx *c, const ole_ynode *cat, const char *pf, ole_desc *d);
/* the description's wire of a name (a role word "contact" / "messenger", or a name of catenary.wires):
 * OLE_WIRE_CONTACT, OLE_WIRE_MESSENGER, OLE_WIRE_EXTRA + i; -1 none.  names: the accepted words, "a, b, c" */
int mf_wire_by_name(const ole_desc *d, const char *name, char *names, size_t n);

#endif
