/* test_cache_limit.c: the modal basis cache's size limit and byte order (modes_cache_limit.c,
 * modes_cache.c): sizes parsed with their units and bad ones refused; entries beyond the limit
 * removed least recently used first, the entry just written last, files that are not entries
 * never; a hit marks its entry used; an entry as a machine of the other byte order writes it
 * (its header's integers byte-swapped, its header checksum stored swapped) is refused as such
 * and never read; the output folder's ledger (base/ledger.c) removes what it lists only. */
#define _DEFAULT_SOURCE 1
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "test.h"
#include "fixtures.h"
#include "base/ledger.h"
#include "reduce/modal_system.h"
#include "reduce/modes_cache.h"

TEST(modes_cache_size_parsed)
{
    char err[OLE_ERRLEN];
    double b = -1;
    const struct { const char *s; double v; } ok[] = {
        { "0", 0 }, { "123", 123 }, { "4G", 4294967296.0 }, { "500M", 524288000.0 }, { "1.5k", 1536 },
        { "2GiB", 2147483648.0 }, { "3MB", 3145728.0 }, { "1T", 1099511627776.0 },
    };
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
        CHECK(ole_modes_cache_parse_size(ok[i].s, &b, err, sizeof err) == OLE_OK);
        CHECK(b == ok[i].v);
    }
    const char *bad[] = { "", "G", "-1", "4X", "4GG", "nan", "1e400", "4 G" };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        CHECK(ole_modes_cache_parse_size(bad[i], &b, err, sizeof err) == OLE_EINPUT);
        CHECK(strstr(err, bad[i]) != NULL);
    }
    setenv("OLESIM_MODES_CACHE_MAX", "1M", 1);
    CHECK(ole_modes_cache_max_env(&b, err, sizeof err) == OLE_OK && b == 1048576.0);
    setenv("OLESIM_MODES_CACHE_MAX", "lots", 1);
    CHECK(ole_modes_cache_max_env(&b, err, sizeof err) == OLE_EINPUT && strstr(err, "OLESIM_MODES_CACHE_MAX") != NULL);
    unsetenv("OLESIM_MODES_CACHE_MAX");
    CHECK(ole_modes_cache_max_env(&b, err, sizeof err) == OLE_OK && b == OLE_MODES_CACHE_MAX_DEFAULT);
}

/* a file of n bytes, its modification time t (s since the epoch) */
static void make_file(const char *dir, const char *name, long n, long t)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "wb");
    for (long i = 0; f && i < n; i++) fputc('x', f);
    if (f) fclose(f);
    struct timespec ts[2] = { { t, 0 }, { t, 0 } };
    utimensat(AT_FDCWD, p, ts, 0);
}

static int exists(const char *dir, const char *name)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return access(p, F_OK) == 0;
}

TEST(modes_cache_trim_least_recently_used)
{
    char dir[] = "/tmp/olesim-test-lru.XXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    /* four entries of 1000 bytes, used at t = 10, 20, 30, 40; the one written last is the oldest-looking (5) */
    make_file(dir, "00000000000000a1.modes", 1000, 10);
    make_file(dir, "00000000000000a2.modes", 1000, 20);
    make_file(dir, "00000000000000a3.modes", 1000, 30);
    make_file(dir, "00000000000000a4.modes", 1000, 40);
    make_file(dir, "00000000000000b0.modes", 1000, 5);
    make_file(dir, "notes.txt", 50000, 1);                      /* not an entry: never counted or removed */
    make_file(dir, "00000000000000a1.modes.tmp.77", 50000, 1);   /* a writer's temporary file: the same */
    CHECK(ole_modes_cache_trim(dir, 0, 0xb0) == 0);              /* no limit */
    CHECK(ole_modes_cache_trim(dir, 5000, 0xb0) == 0);           /* 5000 bytes fit */
    CHECK(ole_modes_cache_trim(dir, 3500, 0xb0) == 2);           /* the two least recently used go */
    CHECK(!exists(dir, "00000000000000a1.modes") && !exists(dir, "00000000000000a2.modes"));
    CHECK(exists(dir, "00000000000000a3.modes") && exists(dir, "00000000000000a4.modes"));
    CHECK(exists(dir, "00000000000000b0.modes"));                /* kept: just written */
    CHECK(exists(dir, "notes.txt") && exists(dir, "00000000000000a1.modes.tmp.77"));
    CHECK(ole_modes_cache_trim(dir, 999, 0xb0) == 3);            /* below one entry: none kept, the new one last */
    CHECK(!exists(dir, "00000000000000b0.modes") && exists(dir, "notes.txt"));
    CHECK(ole_modes_cache_trim("/nonexistent/olesim", 1, 0) == -1);
    char p[512];
    snprintf(p, sizeof p, "%s/notes.txt", dir); unlink(p);
    snprintf(p, sizeof p, "%s/00000000000000a1.modes.tmp.77", dir); unlink(p);
    CHECK(rmdir(dir) == 0);
}

static uint64_t bswap64(uint64_t v) { return __builtin_bswap64(v); }

TEST(modes_cache_other_byte_order_refused)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    char err[OLE_ERRLEN], dir[] = "/tmp/olesim-test-bo.XXXXXX", path[256];
    CHECK(mkdtemp(dir) != NULL);
    ole_modes b;
    CHECK(ole_modes_compute(m, 20, 0, &b, err, sizeof err) == 0);
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    ole_system s;
    CHECK(ole_system_init(&s, m, &o, err, sizeof err) == 0);
    ole_msys ms, ld;
    CHECK(ole_msys_init(&ms, &s, &b, 20, NULL, NULL, 0, err, sizeof err) == 0);
    const uint64_t key = ole_modes_cache_key(m, 20, 0, 0, 0);
    CHECK(ole_modes_cache_save(dir, key, &ms) == 0);
    snprintf(path, sizeof path, "%s/%016llx.modes", dir, (unsigned long long)key);

    /* a hit marks the entry used: its modification time set to now */
    struct timespec old[2] = { { 1000, 0 }, { 1000, 0 } };
    CHECK(utimensat(AT_FDCWD, path, old, 0) == 0);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_HIT);
    ole_msys_free(&ld);
    struct stat st;
    CHECK(stat(path, &st) == 0 && st.st_mtime > 1000000000);

    /* the header as a machine of the other byte order writes it (modes_cache.c's cache_head, 120 bytes:
     * magic and version as characters, then 10 64-bit integers, the last its checksum of the bytes before) */
    unsigned char h[120];
    FILE *f = fopen(path, "r+b");
    CHECK(f && fread(h, 1, sizeof h, f) == sizeof h);
    for (int w = 0; w < 10; w++) {
        uint64_t v;
        memcpy(&v, h + 32 + 8 * w, 8);
        v = bswap64(v);
        memcpy(h + 32 + 8 * w, &v, 8);
    }
    uint64_t sum = 0xcbf29ce484222325ull;
    for (int i = 0; i < 112; i++) sum = (sum ^ h[i]) * 0x100000001b3ull;
    sum = bswap64(sum);
    memcpy(h + 112, &sum, 8);
    CHECK(f && fseek(f, 0, SEEK_SET) == 0 && fwrite(h, 1, sizeof h, f) == sizeof h);
    if (f) fclose(f);
    memset(&ld, 0, sizeof ld);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_FOREIGN);
    CHECK(ld.map == NULL && ld.w2 == NULL);                    /* nothing read, nothing allocated */
    /* the same header with its checksum stored in this machine's order: a damaged entry, not a foreign one */
    sum = bswap64(sum);
    f = fopen(path, "r+b");
    CHECK(f && fseek(f, 112, SEEK_SET) == 0 && fwrite(&sum, 8, 1, f) == 1);
    if (f) fclose(f);
    CHECK(ole_modes_cache_load(dir, key, &s, &ld) == OLE_CACHE_INVALID);
    unlink(path);
    rmdir(dir);
    ole_msys_free(&ms);
    ole_system_free(&s);
    ole_modes_free(&b);
    ole_model_free(m);
    ole_desc_free(&d);
}

TEST(ledger_removes_what_it_lists)
{
    char dir[] = "/tmp/olesim-test-ledger.XXXXXX", p[512], err[OLE_ERRLEN];
    CHECK(mkdtemp(dir) != NULL);
    snprintf(p, sizeof p, "%s/sub", dir);
    CHECK(mkdir(p, 0777) == 0);
    make_file(dir, "a.csv", 10, 100);
    make_file(dir, "mine.txt", 10, 100);       /* the user's */
    make_file(p, "b.csv", 10, 100);
    CHECK(ole_ledger_add(dir, "summary.json") == 0 && !exists(dir, OLE_LEDGER_NAME));   /* not listed: removed anyway */
    CHECK(ole_ledger_add(dir, "a.csv") == 0);
    CHECK(ole_ledger_add(dir, "gone.csv") == 0);   /* listed, already removed: fine */
    CHECK(ole_ledger_add(dir, "sub/") == 0);
    CHECK(ole_ledger_add(p, "b.csv") == 0);
    CHECK(ole_ledger_add(dir, "../escape") == 0 && ole_ledger_add(dir, "/etc/passwd") == 0);   /* never followed */
    CHECK(ole_ledger_clear(dir, err, sizeof err) == OLE_OK);
    CHECK(!exists(dir, "a.csv") && !exists(dir, "sub") && exists(dir, "mine.txt") && !exists(dir, OLE_LEDGER_NAME));
    CHECK(ole_ledger_clear(dir, err, sizeof err) == OLE_OK);   /* no ledger: nothing to do */
    /* a folder the ledger lists keeps the user's file in it, and so itself */
    CHECK(mkdir(p, 0777) == 0);
    make_file(p, "b.csv", 10, 100);
    make_file(p, "own.txt", 10, 100);
    CHECK(ole_ledger_add(dir, "sub/") == 0 && ole_ledger_add(p, "b.csv") == 0);
    CHECK(ole_ledger_clear(dir, err, sizeof err) == OLE_OK);
    CHECK(exists(dir, "sub") && exists(dir, "sub/own.txt") && !exists(dir, "sub/b.csv"));
    /* a file of the ledger's name that is not a ledger: neither read nor removed, nor appended to */
    make_file(dir, OLE_LEDGER_NAME, 0, 100);
    snprintf(p, sizeof p, "%s/%s", dir, OLE_LEDGER_NAME);
    FILE *f = fopen(p, "w");
    if (f) { fputs("mine.txt\n", f); fclose(f); }
    CHECK(ole_ledger_clear(dir, err, sizeof err) == OLE_EIO && strstr(err, OLE_LEDGER_NAME) != NULL);
    CHECK(exists(dir, "mine.txt") && exists(dir, OLE_LEDGER_NAME));
    CHECK(ole_ledger_add(dir, "c.csv") == -1);
    snprintf(p, sizeof p, "rm -rf '%s'", dir);
    CHECK(system(p) == 0);
}
