/* random_keys.h: the model file's random keys (random_keys.c): catenary.random_geometry and
 * pantographs[].base, their key lists (for ole_model_file_keys), and the copy / free of the
 * tables they own. */
#ifndef OLE_RANDOM_KEYS_H
#define OLE_RANDOM_KEYS_H
#include "olesim.h"
#include "input/fields.h"

/* NULL-terminated; the counts (without the NULL) for the key groups' static table */
#define MF_RG_NKEYS 7
#define MF_PSD_NKEYS 4
#define MF_BASE_NKEYS 7
extern const char *const mf_random_geometry_keys[MF_RG_NKEYS + 1], *const mf_psd_keys[MF_PSD_NKEYS + 1],
                  *const mf_base_keys[MF_BASE_NKEYS + 1];
/* catenary.random_geometry of root into d->random_geometry (after the catenary and the simulation:
 * its band is checked against the line's length and the mesh's element length) */
int mf_random_geometry(const mf_ctx *c, const ole_ynode *root, ole_desc *d);
/* pantographs[i].base (it: the pantograph's mapping, pf its field) into b; travel_m: the run's length */
int mf_panto_base(const mf_ctx *c, const ole_ynode *it, const char *pf, double travel_m, ole_base_def *b);
#endif
