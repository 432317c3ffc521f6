/* fields.h: typed, checked reads of a YAML tree's fields (fields.c), shared by the file readers
 * of src/input/.  Each returns 0, or 1 with "FILE:LINE: FIELD: what" in the context's err. */
#ifndef OLE_FIELDS_H
#define OLE_FIELDS_H
#include "olesim.h"

/* where a reader is: the file (for messages), the caller's err buffer; travel_m > 0: the length
 * the travel keys (simulation.start_x_m, end_x_m, window_m, pantographs[].offset_m) are checked
 * against instead of the catenary's (a route's length) */
typedef struct { const char *file; char *err; size_t errlen; double travel_m; } mf_ctx;

/* allowed interval lo <(=) v <(=) hi; why explains a bound taken from elsewhere */
typedef struct { double lo, hi; int lo_open, hi_open; const char *why; } mf_rng;
#define ANY      ((mf_rng){ -HUGE_VAL, HUGE_VAL, 0, 0, NULL })
#define POS      ((mf_rng){ 0, HUGE_VAL, 1, 0, NULL })
#define NONNEG   ((mf_rng){ 0, HUGE_VAL, 0, 0, NULL })
#define UPTO(h)  ((mf_rng){ 0, (h), 1, 0, NULL })   /* > 0 and <= h */
#define BELOW(h) ((mf_rng){ 0, (h), 1, 1, NULL })   /* > 0 and < h */
#define INDEX(n) ((mf_rng){ 0, (n) - 1, 0, 0, "(an index into masses_kg)" })

/* a field's dotted path, e.g. catenary.spans[1].length_m; paths longer are cut, never overflowed */
typedef struct { char s[256]; } mf_path;
mf_path mf_path_fmt(const char *fmt, ...);
mf_path mf_key_path(const char *parent, const char *key);
mf_path mf_idx_path(const char *parent, int i);

/* "FILE:LINE: FIELD: what" at node `at`; returns 1 */
int mf_fail(const mf_ctx *c, const ole_ynode *at, const char *field, const char *fmt, ...);
/* names[] (NULL-terminated) as "a, b, c" */
void mf_join(const char *const *names, char *buf, size_t n);
/* every key of map m is one of known[] (NULL-terminated) */
int mf_check_keys(const mf_ctx *c, const ole_ynode *m, const char *pf, const char *const *known);
/* node n is of the kind asked (what: its name in the message) */
int mf_want(const mf_ctx *c, const ole_ynode *n, const char *f, ole_ykind kind, const char *what);
/* *out = map[key], checked to be of the given kind; NULL when absent and optional */
int mf_child(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req,
             ole_ykind kind, const char *what, const ole_ynode **out);
int mf_in_range(double v, mf_rng r);
int mf_out_of_range(const mf_ctx *c, const ole_ynode *n, const char *f, double v, mf_rng r);
/* scalar node n as a finite number in r */
int mf_scalar_num(const mf_ctx *c, const ole_ynode *n, const char *f, mf_rng r, double *out);
/* map[key] as a number in r; def when absent and optional */
int mf_num(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req, double def,
           mf_rng r, double *out);
int mf_integer(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req, int def,
               mf_rng r, int *out);
/* map[key] as a sequence of nmin..nmax numbers in r; *n = 0 and out untouched when absent */
int mf_num_list(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req,
                int nmin, int nmax, mf_rng r, double *out, int *n);
/* map[key] as the index of one of names[] (NULL-terminated) */
int mf_choice(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req,
              const char *const *names, int def, int *out);
/* map[key] as an optional sequence of at most nmax items */
int mf_seq(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int nmax, const ole_ynode **l);
/* a mapping of numbers only, described by a table: fl[i] is the field known[i]
 * (known[] NULL-terminated, one entry per field) */
typedef struct { int req; double def; mf_rng r; double *out; } mf_numfield;
int mf_num_map(const mf_ctx *c, const ole_ynode *parent, const char *pf, const char *key, int req,
               const char *const *known, const mf_numfield *fl);
#endif
