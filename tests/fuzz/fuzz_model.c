/* fuzz_model.c: libFuzzer harness for the model-file reader and --set handling
 * (src/input/yaml_tree.c, src/input/model_file.c) and the model compiler (mesh, static
 * equilibrium, matrices).  Input: a YAML model text, optionally followed by a
 * line "#--set" and up to MAX_SETS lines, each one --set KEY=VALUE assignment.
 * Valid descriptions of at most MAX_NODES mesh nodes are compiled (larger ones
 * would only time out).  Besides the sanitizers' reports, it aborts when a
 * failure gives no message, or a compiled model's static state is not finite.
 * Built and run by `make fuzz FUZZ_SECONDS=N` (tests/fuzz/run.sh).  Seeds: tests/fuzz/corpus/;
 * tests/fuzz/regressions/: inputs that once failed (fuzz-*: found by the fuzzer, review-*: by
 * reading the code, confirmed here), each of which must pass now. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"

#define SEP "#--set\n"
#define MAX_SETS 4
#define MAX_NODES 20000

/* tests/test_hardening.c includes this file with FUZZ_CHECK as a unit-test CHECK, to replay
 * tests/fuzz/regressions/ and the seed corpus in the unit suite */
#ifndef FUZZ_CHECK
#define FUZZ_CHECK(cond) do { if (!(cond)) abort(); } while (0)
#endif
#define must(cond) FUZZ_CHECK(cond)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1), err[OLE_ERRLEN];
    const char *sets[MAX_SETS];
    int n_sets = 0, rc = OLE_OK;
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    char *sep = strstr(text, SEP);            /* at the start or after a newline */
    while (sep && sep != text && sep[-1] != '\n') sep = strstr(sep + 1, SEP);
    if (sep) {
        char *p = sep + strlen(SEP);
        *sep = '\0';
        while (n_sets < MAX_SETS && *p) {
            sets[n_sets++] = p;
            char *nl = strchr(p, '\n');
            if (!nl) break;
            *nl = '\0';
            p = nl + 1;
        }
    }
    err[0] = '\0';
    ole_ynode *root = ole_yaml_parse_string(text, "fuzz.yaml", err, sizeof err);
    must(root || err[0]);
    for (int i = 0; root && i < n_sets && !rc; i++) {
        err[0] = '\0';
        rc = ole_yaml_set(root, sets[i], err, sizeof err);
        must(!rc || err[0]);
    }
    if (root && !rc) {
        ole_desc d;
        err[0] = '\0';
        rc = ole_desc_from_yaml(root, "fuzz.yaml", &d, err, sizeof err);
        must(rc == OLE_OK || (rc == OLE_EINPUT && err[0] && !d.spans && !d.masses));
        if (rc == OLE_OK && ole_desc_mesh_nodes(&d) <= MAX_NODES) {
            ole_model *m = NULL;
            err[0] = '\0';
            int crc = ole_model_compile(&d, &m, err, sizeof err);
            must(crc == OLE_OK ? m != NULL : m == NULL && err[0]);
            if (m) {
                must(m->n_nodes <= 2 * MAX_NODES);   /* the estimate is close (rounding per interval) */
                for (int i = 0; i < 2 * m->n_nodes; i++) must(isfinite(m->y_static[i]));
                for (int i = 0; i < m->n_droppers; i++) must(isfinite(m->droppers[i].static_force_N));
            }
            ole_model_free(m);
        }
        if (rc == OLE_OK) ole_desc_free(&d);
    }
    ole_yaml_free(root);
    free(text);
    return 0;
}
