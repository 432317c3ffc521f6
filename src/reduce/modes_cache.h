/* modes_cache.h: the modal basis cache (modes_cache.c): key, load, atomic save. */
#ifndef OLE_MODES_CACHE_H
#define OLE_MODES_CACHE_H
#include "olesim.h"
#include "reduce/modal_system.h"

enum { OLE_CACHE_HIT = 0, OLE_CACHE_ABSENT = 1, OLE_CACHE_INVALID = 2 };
/* hash of everything that determines the basis and its static correction vectors */
uint64_t ole_modes_cache_key(const ole_model *m, int n_modes, double fmax_hz, int modal_static, double contact_step_m);
/* OLE_CACHE_HIT (ms set up as by ole_msys_init and ole_msys_resflex, ready to integrate),
 * _ABSENT, or _INVALID (truncated, corrupt, other version or other model: nothing allocated) */
int ole_modes_cache_load(const char *dir, uint64_t key, const ole_system *s, ole_msys *ms);
/* the modal system's basis rows, frequencies and residual flexibility (ms->Fel; may be NULL),
 * via a temporary file renamed into place; 0 or -1 (nothing left behind) */
int ole_modes_cache_save(const char *dir, uint64_t key, const ole_msys *ms);

#endif
