/* test_hardening.c: issue 7 in the library: the mesh-size and memory estimates
 * (src/input/limits.c) and the refusals they drive, the static equilibrium's failures
 * (a dropper needing compression named, a non-finite state refused), a run's
 * input checks before anything is allocated, ole_output_prepare; and every kept
 * fuzzing finding (tests/fuzz/regressions/) and seed (tests/fuzz/corpus/) replayed
 * through the libFuzzer harness, its checks as CHECKs. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "olesim.h"
#include "test.h"

#define FUZZ_CHECK(cond) CHECK(cond)
#include "fuzz/fuzz_model.c"

#define REF_MODEL "models/en50318_2002.yaml"
#define SMALL_MODEL "tests/cli/small.yaml"

TEST(hardening_mesh_estimate_and_memory)
{
    ole_desc d;
    ole_model *m = NULL;
    char err[OLE_ERRLEN] = "";
    CHECK(ole_desc_load(REF_MODEL, NULL, 0, &d, err, sizeof err) == OLE_OK);
    CHECK(ole_model_compile(&d, &m, err, sizeof err) == OLE_OK);
    if (!m) { printf("    %s\n", err); ole_desc_free(&d); return; }
    CHECK_CLOSE(ole_desc_mesh_nodes(&d), (double)m->n_nodes, 0);   /* exact without lumped masses */
    CHECK(ole_check_memory(&d, 250, err, sizeof err) == OLE_OK);
    CHECK(ole_memory_estimate(&d, 250) > ole_memory_estimate(&d, 0));
    CHECK(ole_machine_memory_bytes() > 1e8);
    NOTE("reference model: %d nodes, estimated %.0f MB to compile, %.0f MB to run at 250 km/h; machine %.1f GB",
         m->n_nodes, ole_memory_estimate(&d, 0) / 1e6, ole_memory_estimate(&d, 250) / 1e6, ole_machine_memory_bytes() / 1e9);
    ole_model_free(m);
    ole_desc_free(&d);

    /* 100000 spans: 48 million nodes, refused before anything is built */
    const char *big[] = { "catenary.spans.0.repeat=100000" };
    CHECK(ole_desc_load(SMALL_MODEL, big, 1, &d, err, sizeof err) == OLE_OK);
    CHECK_CLOSE(ole_desc_mesh_nodes(&d), 2 * (100000 * 240.0 + 1), 0);
    CHECK(ole_check_memory(&d, 0, err, sizeof err) == OLE_EINPUT);
    CHECK(strstr(err, "GB of memory, the machine has") && strstr(err, "4.8e+07 mesh nodes"));
    ole_desc_free(&d);
    /* a run of 86 million samples */
    const char *longrun[] = { "catenary.spans.0.repeat=100", "simulation.sample_hz=1e6" };
    CHECK(ole_desc_load(SMALL_MODEL, longrun, 2, &d, err, sizeof err) == OLE_OK);
    CHECK(ole_check_memory(&d, 0, err, sizeof err) == OLE_OK);
    CHECK(ole_check_memory(&d, 250, err, sizeof err) == OLE_EINPUT && strstr(err, "8.64e+07 output samples"));
    ole_desc_free(&d);
    /* a tiny element: the compiler itself refuses a mesh whose node count would overflow */
    const char *tiny[] = { "simulation.element_max_m=1e-300" };
    CHECK(ole_desc_load(SMALL_MODEL, tiny, 1, &d, err, sizeof err) == OLE_OK);
    CHECK(ole_model_compile(&d, &m, err, sizeof err) == OLE_EINPUT && m == NULL);
    CHECK(strstr(err, "the mesh would have") != NULL);
    ole_desc_free(&d);
}

TEST(hardening_static_failures)
{
    ole_desc d;
    ole_model *m = NULL;
    char err[OLE_ERRLEN] = "";
    const char *sag[] = { "catenary.spans.0.presag_mm=[0, 0, 1000, 0, 0]" };
    CHECK(ole_desc_load(SMALL_MODEL, sag, 1, &d, err, sizeof err) == OLE_OK);
    CHECK(ole_model_compile(&d, &m, err, sizeof err) == OLE_OK);
    if (m) {
        CHECK(m->warn_compression == 2);   /* mid-span dropper of both spans */
        CHECK(m->compression_dropper >= 0 && m->compression_dropper < m->n_droppers);
        const ole_dropper *dr = &m->droppers[m->compression_dropper];
        CHECK(dr->k == 2 && dr->x_m == 30.0 + 60.0 * dr->span && m->compression_N > 100);
        NOTE("1 m pre-sag: dropper %d of span %d needs %.1f N of compression", dr->k + 1, dr->span + 1, m->compression_N);
    }
    ole_model_free(m);
    ole_desc_free(&d);
    m = NULL;
    CHECK(ole_desc_load(SMALL_MODEL, NULL, 0, &d, err, sizeof err) == OLE_OK);
    CHECK(ole_model_compile(&d, &m, err, sizeof err) == OLE_OK && m && m->warn_compression == 0 && m->compression_dropper == -1);
    ole_model_free(m);
    ole_desc_free(&d);
    m = NULL;
    const char *inf[] = { "catenary.mast_height_m=1e308" };
    CHECK(ole_desc_load(SMALL_MODEL, inf, 1, &d, err, sizeof err) == OLE_OK);
    CHECK(ole_model_compile(&d, &m, err, sizeof err) == OLE_ENUM && m == NULL);
    CHECK(strstr(err, "static equilibrium: non-finite") != NULL);
    ole_desc_free(&d);
}

TEST(hardening_run_checks_and_outputs)
{
    ole_desc d;
    ole_model *m = NULL;
    ole_run_opts o;
    ole_results r;
    char err[OLE_ERRLEN] = "";
    const char *two[] = { "pantographs=[{masses_kg: [7.2, 15], stiffness_N_m: [4200, 50], damping_Ns_m: [10, 90], "
                          "static_force_N: 120, contact_stiffness_N_m: 50000}, {masses_kg: [7.2, 15], "
                          "stiffness_N_m: [4200, 50], damping_Ns_m: [10, 90], static_force_N: 120, "
                          "contact_stiffness_N_m: 50000, offset_m: 110}]", "simulation.element_max_m=0.5" };
    CHECK(ole_desc_load(SMALL_MODEL, two, 2, &d, err, sizeof err) == OLE_OK);
    CHECK(ole_model_compile(&d, &m, err, sizeof err) == OLE_OK);
    if (!m) { printf("    %s\n", err); ole_desc_free(&d); return; }
    ole_run_opts_default(&m->desc, &o);
    memset(&r, 0x5a, sizeof r);                      /* garbage: ole_simulate must clear it on every return */
    CHECK(ole_simulate(m, &o, &r, err, sizeof err) == OLE_EINPUT);
    CHECK(strstr(err, "pantograph 1 (110 m behind the first) ends the run at 10 m") != NULL);
    CHECK(r.t_s == NULL && r.events == NULL);
    ole_results_free(&r);
    o.speed_kmh = 1e-300;                            /* a count of samples that fits nothing */
    memset(&r, 0x5a, sizeof r);
    CHECK(ole_simulate(m, &o, &r, err, sizeof err) == OLE_EINPUT && r.t_s == NULL);
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);

    /* an earlier run's summary.json is removed before a run into its folder */
    char dir[] = "/tmp/olesim_prep_XXXXXX", path[64];
    CHECK(mkdtemp(dir) != NULL);
    snprintf(path, sizeof path, "%s/summary.json", dir);
    FILE *f = fopen(path, "w");
    if (f) { fputs("{}\n", f); fclose(f); }
    CHECK(access(path, F_OK) == 0);
    CHECK(ole_output_prepare(dir, err, sizeof err) == OLE_OK && access(path, F_OK) != 0);
    CHECK(ole_output_prepare(dir, err, sizeof err) == OLE_OK);            /* nothing to remove */
    CHECK(ole_output_prepare("/nonexistent/dir", err, sizeof err) == OLE_OK);
    rmdir(dir);
}

/* every file of a folder through the harness; returns how many */
static int replay(const char *dir)
{
    DIR *dp = opendir(dir);
    struct dirent *e;
    int n = 0;
    if (!dp) return 0;
    while ((e = readdir(dp))) {
        char path[1024];
        if (e->d_name[0] == '.') continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        FILE *f = fopen(path, "rb");
        if (!f) continue;
        static unsigned char buf[1 << 16];
        size_t len = fread(buf, 1, sizeof buf, f);
        fclose(f);
        int before = ole_test_failures;
        LLVMFuzzerTestOneInput(buf, len);
        if (ole_test_failures != before) printf("    (input %s)\n", path);
        n++;
    }
    closedir(dp);
    return n;
}

TEST(hardening_fuzz_regressions_replay)
{
    int nr = replay("tests/fuzz/regressions"), nc = replay("tests/fuzz/corpus");
    NOTE("%d kept fuzzing findings and %d seeds replayed through tests/fuzz/fuzz_model.c", nr, nc);
    CHECK(nc >= 10);
}
