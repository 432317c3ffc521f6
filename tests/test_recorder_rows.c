/* test_recorder_rows.c: the modal recorder's rows (modal_system.c, the successor of the recorder's
 * DOF list): the DOF rows name each DOF once and every mast's free contact-wire DOF among them,
 * also when two masts share a node; each functional row names each of its DOFs once. */
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"
#include "reduce/modal_system.h"

/* 1 when the n DOFs are distinct and each of want[0..nw) is among them (want -1: none) */
static int once_each(const int *dof, int n, const int *want, int nw)
{
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++)
            if (dof[i] == dof[j]) return 0;
    for (int k = 0; k < nw; k++) {
        int found = want[k] < 0;
        for (int i = 0; i < n && !found; i++) found = dof[i] == want[k];
        if (!found) return 0;
    }
    return 1;
}

static void rows_of(ole_model *m, int *n_rec, int *ok_rec, int *ok_fun)
{
    char err[OLE_ERRLEN];
    ole_run_opts o;
    ole_run_opts_default(&m->desc, &o);
    ole_system s;
    ole_msys ms;
    *n_rec = -1; *ok_rec = *ok_fun = 0;
    if (ole_system_init(&s, m, &o, err, sizeof err)) return;
    if (ole_msys_alloc(&ms, &s, 4, 0, 1, err, sizeof err) == OLE_OK) {
        int *want = malloc(sizeof *want * (size_t)m->n_masts);
        for (int i = 0; want && i < m->n_masts; i++) want[i] = m->nodes[m->mast_node_c[i]].dof_u;
        *n_rec = ms.n_rec;
        *ok_rec = want && once_each(ms.rec_dof, ms.n_rec, want, m->n_masts);
        *ok_fun = 1;
        for (int i = 0; i < ms.n_fun; i++) *ok_fun &= once_each(ms.fun_dof + OLE_MSYS_FUN_W * i, ms.fun_nc[i], NULL, 0);
        free(want);
        ole_msys_free(&ms);
    }
    ole_system_free(&s);
}

TEST(recorder_rows_list_each_dof_once)
{
    ole_desc d;
    fx_reference_spans(&d, 4);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    int n_rec, ok_rec, ok_fun, free_masts = 0;
    for (int i = 0; i < m->n_masts; i++) free_masts += m->nodes[m->mast_node_c[i]].dof_u >= 0;
    rows_of(m, &n_rec, &ok_rec, &ok_fun);
    CHECK(ok_rec && ok_fun);
    CHECK(n_rec == free_masts);
    NOTE("%d masts, %d with a free contact-wire DOF: %d DOF rows", m->n_masts, free_masts, n_rec);
    /* two inner masts on one node (as where two supports meet): its DOF listed once */
    int keep = m->mast_node_c[2];
    m->mast_node_c[2] = m->mast_node_c[1];
    rows_of(m, &n_rec, &ok_rec, &ok_fun);
    CHECK(ok_rec && ok_fun);
    CHECK(n_rec == free_masts - 1);
    m->mast_node_c[2] = keep;
    ole_model_free(m);
    ole_desc_free(&d);
}
