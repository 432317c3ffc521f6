/* test_modes_cache.c: the modal basis cache (modes_cache.c, format 4): an entry saved from a
 * modal system (modes + static correction vectors + residual flexibility) loads back, mapped,
 * as the same system bit for bit; a byte changed anywhere in the file (header or any section),
 * a truncated or extended file, another key's file under this key's name are refused (nothing
 * allocated, no mapping left), so is a format-3 entry (its magic, under a valid header checksum),
 * and so are a FIFO (without blocking) and a directory in its place;
 * ole_msys_free on a loaded system unmaps it. */
#define _DEFAULT_SOURCE 1
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>
#include "test.h"
#include "fixtures.h"
#include "reduce/modal_system.h"
#include "reduce/modes_cache.h"

static int same(const double *a, const double *b, size_t n)
{
    return (n == 0) || (a && b && memcmp(a, b, sizeof *a * n) == 0);
}

/* the loaded system equals the saved one in everything the time loop reads */
static int same_system(const ole_msys *a, const ole_msys *b)
{
    size_t N = (size_t)a->N, nc = (size_t)a->m->n_nodes_c;
    return a->N == b->N && a->n_eig == b->n_eig && a->n_static == b->n_static && a->n_rec == b->n_rec
           && same(a->w2, b->w2, N) && same(a->cd, b->cd, N) && same(a->umax, b->umax, N)
           && same(a->phic, b->phic, 2 * nc * N) && same(a->B, b->B, (size_t)a->nd * N)
           && same(a->phirec, b->phirec, ((size_t)a->n_rec + (size_t)a->n_fun) * N) && a->n_fun == b->n_fun && !memcmp(a->rec_dof, b->rec_dof, sizeof(int) * (size_t)a->n_rec)
           && same(a->Fel, b->Fel, ole_msys_resflex_size(a)) && same(a->inv_w2, b->inv_w2, N);
}

static long file_size(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 ? (long)st.st_size : -1;
}

static int poke(const char *p, long off, int xor_mask)
{
    FILE *f = fopen(p, "r+b");
    if (!f) return -1;
    int c = (fseek(f, off, SEEK_SET) == 0) ? fgetc(f) : EOF;
    int ok = c != EOF && fseek(f, off, SEEK_SET) == 0 && fputc(c ^ xor_mask, f) != EOF;
    return fclose(f) == 0 && ok ? 0 : -1;
}

/* the header's first 8 bytes set to magic and its checksum (FNV-1a over its first 112 bytes,
 * stored at byte 112: modes_cache.c's cache_head, 120 bytes) recomputed */
static int set_magic(const char *p, const char *magic)
{
    unsigned char h[120];
    FILE *f = fopen(p, "r+b");
    if (!f) return -1;
    int ok = fread(h, 1, sizeof h, f) == sizeof h;
    memcpy(h, magic, 8);
    uint64_t sum = 0xcbf29ce484222325ull;
    for (int i = 0; i < 112; i++) sum = (sum ^ h[i]) * 0x100000001b3ull;
    memcpy(h + 112, &sum, sizeof sum);
    ok = ok && fseek(f, 0, SEEK_SET) == 0 && fwrite(h, 1, sizeof h, f) == sizeof h;
    return fclose(f) == 0 && ok ? 0 : -1;
}

TEST(modes_cache_roundtrip_and_damage)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    char err[OLE_ERRLEN], dir[] = "/tmp/olesim-test-cache.XXXXXX", path[256], other[256];
    CHECK(mkdtemp(dir) != NULL);
    ole_modes b;
    CHECK(ole_modes_compute(m, 40, 0, &b, err, sizeof err) == 0);
    double *ps = NULL, *ws = NULL;
    int ns = 0;
    CHECK(ole_modes_static(m, &b, 40, 0, &ps, &ws, &ns, err, sizeof err) == 0);
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    ole_system s;
    CHECK(ole_system_init(&s, m, &o, err, sizeof err) == 0);
    ole_msys ms, ld;
    CHECK(ole_msys_init(&ms, &s, &b, 40, ps, ws, ns, err, sizeof err) == 0);
    CHECK(ole_msys_resflex(&ms, err, sizeof err) == 0);
    const uint64_t key = 0x0123456789abcdefull;
    CHECK(ole_modes_cache_save(dir, key, &ms) == 0);
    snprintf(path, sizeof path, "%s/%016llx.modes", dir, (unsigned long long)key);
    snprintf(other, sizeof other, "%s/%016llx.modes", dir, (unsigned long long)(key + 1));
    long size = file_size(path);
    size_t words = (size_t)(2 * m->n_nodes_c + 2 * ms.nd + ms.n_rec + (1 + OLE_MSYS_FUN_W) * ms.n_fun) + 2 * (size_t)ms.N
                   + (size_t)ms.N * (size_t)(2 * m->n_nodes_c + ms.nd + ms.n_rec + ms.n_fun) + ole_msys_resflex_size(&ms);
    NOTE("entry of %d modes + %d static vectors: %ld bytes (%zu payload words: rows at %d contact-wire nodes, %d droppers, "
         "%d DOF rows of %d, %d functional rows)", ms.n_eig, ms.n_static, size, words, m->n_nodes_c, ms.nd, ms.n_rec, m->n_dof,
         ms.n_fun);
    CHECK(size > (long)(8 * words) && size < (long)(8 * words) + 256);   /* header + payload, nothing else */

    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_HIT);
    CHECK(ld.map != NULL && !ld.rows_own);
    CHECK(same_system(&ms, &ld));
    ole_msys_free(&ld);
    CHECK(ld.map == NULL);
    CHECK(ole_modes_cache_load(dir, key + 1, &s, &ld) == OLE_CACHE_ABSENT);

    /* one byte changed: in the header (magic, version, key, sizes, checksums) and across the payload */
    long offs[32];
    int no = 0;
    const long head[] = { 0, 9, 33, 41, 49, 57, 65, 73, 81, 89, 97, 105, 113 };
    for (size_t i = 0; i < sizeof head / sizeof head[0]; i++) offs[no++] = head[i];
    for (int i = 1; i < 12; i++) offs[no++] = size * i / 12 + 3;
    offs[no++] = size - 1;
    int refused = 0;
    for (int i = 0; i < no; i++) {
        CHECK(poke(path, offs[i], 0x10) == 0);
        int c = ole_modes_cache_load(dir, key, &s, &ld);
        refused += c == OLE_CACHE_INVALID;
        if (c != OLE_CACHE_INVALID) printf("    byte %ld of %ld changed: not refused (%d)\n", offs[i], size, c);
        if (c == OLE_CACHE_HIT) ole_msys_free(&ld);
        CHECK(poke(path, offs[i], 0x10) == 0);
    }
    NOTE("%d of %d one-byte changes refused", refused, no);
    CHECK(refused == no);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_HIT);   /* restored */
    if (ld.map) ole_msys_free(&ld);

    /* a format-3 entry (per-DOF recovery rows): its magic under a header checksum made valid again is refused;
     * the same rewrite with format 4's magic is a hit (so the magic alone refused it) */
    CHECK(set_magic(path, "OLEMODE3") == 0);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_INVALID);
    CHECK(set_magic(path, "OLEMODE4") == 0);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_HIT);
    if (ld.map) ole_msys_free(&ld);

    /* truncated by one word, extended by one word */
    CHECK(truncate(path, size - 8) == 0);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_INVALID);
    CHECK(truncate(path, size + 8) == 0);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_INVALID);
    CHECK(truncate(path, 40) == 0);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_INVALID);

    /* another key's entry under this key's name */
    CHECK(ole_modes_cache_save(dir, key + 1, &ms) == 0);
    CHECK(rename(other, path) == 0);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_INVALID);
    unlink(path);

    /* a FIFO (must not block) or a directory in the entry's place: refused; saving over a directory fails cleanly */
    CHECK(mkfifo(path, 0600) == 0);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_INVALID);
    unlink(path);
    CHECK(mkdir(path, 0700) == 0);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_INVALID);
    CHECK(ole_modes_cache_save(dir, key, &ms) == -1);
    rmdir(path);
    rmdir(dir);

    ole_msys_free(&ms);
    ole_system_free(&s);
    free(ps); free(ws);
    ole_modes_free(&b);
    ole_model_free(m);
    ole_desc_free(&d);
}
