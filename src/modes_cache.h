/* modes_cache.h: the modal basis cache (modes_cache.c): key, load, atomic save. */
#ifndef OLE_MODES_CACHE_H
#define OLE_MODES_CACHE_H
#include "olesim.h"

enum { OLE_CACHE_HIT = 0, OLE_CACHE_ABSENT = 1, OLE_CACHE_INVALID = 2 };
/* hash of everything that determines the basis and its static correction vectors */
uint64_t ole_modes_cache_key(const ole_model *m, int n_modes, double fmax_hz, int modal_static, double contact_step_m);
/* OLE_CACHE_HIT (b, *phi_s, *w2_s, *ns, *fel, *nfel allocated), _ABSENT, or _INVALID (truncated, corrupt,
 * other version or other model: nothing allocated) */
int ole_modes_cache_load(const char *dir, uint64_t key, const ole_model *m, ole_modes *b,
                         double **phi_s, double **w2_s, int *ns, double **fel, size_t *nfel);
/* the first N modes of b, the ns static vectors and the nfel residual-flexibility entries
 * (ole_msys.Fel; may be 0), via a temporary file renamed into place;
 * 0 or -1 (nothing left behind) */
int ole_modes_cache_save(const char *dir, uint64_t key, const ole_modes *b, int N,
                         const double *phi_s, const double *w2_s, int ns, const double *fel, size_t nfel);

#endif
