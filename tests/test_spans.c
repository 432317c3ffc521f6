/* test_spans.c: per-span statistics (src/post/spans.c) against closed forms on a made-up
 * record: a force 100 N + a_s sin(2 pi (x - x0) / L) in each span, sampled 100 times a span,
 * has mean 100 N and sigma a_s sqrt(50/101) over the span's 101 samples (both masts);
 * only spans wholly inside the window count; the ranking puts contact loss first. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "post/spans.h"

TEST(spans_stats_closed_form_and_rank)
{
    enum { NSPAN = 4, PER = 100, NS = NSPAN * PER + 1 };
    double L = 50, amp[NSPAN] = { 10, 30, 20, 40 }, mast[NSPAN + 1];
    static double x[NS], f[NS];
    for (int s = 0; s <= NSPAN; s++) mast[s] = s * L;
    for (int k = 0; k < NS; k++) {
        int s = k / PER < NSPAN ? k / PER : NSPAN - 1;
        x[k] = k * L / PER;
        f[k] = 100 + amp[s] * sin(2 * OLE_PI * (x[k] - mast[s]) / L);
    }
    f[PER / 4 + 1] = 0;   /* one sample without contact in span 1 */
    ole_model m;
    ole_results r;
    memset(&m, 0, sizeof m);
    memset(&r, 0, sizeof r);
    m.n_masts = NSPAN + 1;
    m.mast_x_m = mast;
    m.desc.window_m[0] = 0;
    m.desc.window_m[1] = 3 * L + 10;   /* spans 1-3 wholly inside, span 4 not */
    r.n_panto = 1;
    r.n_samples = NS;
    r.x_m = x;
    r.force_N = f;
    r.force_filt_N = f;
    ole_span_stat *v = NULL;
    int n = -1, order[8];
    CHECK(ole_span_stats(&m, &r, &v, &n) == OLE_OK);
    CHECK(n == 3);
    if (n != 3) { free(v); return; }
    for (int s = 1; s < 3; s++) {
        CHECK(v[s].span == s && v[s].s.n == PER + 1);
        CHECK_CLOSE(v[s].s.mean_N, 100.0, 1e-9);
        CHECK_CLOSE(v[s].s.std_N, amp[s] * sqrt(50.0 / 101.0), 1e-9);
        CHECK_CLOSE(v[s].s.max_N, 100 + amp[s], 1e-9);
        CHECK(v[s].s.loss_pct == 0);
    }
    CHECK_CLOSE(v[0].s.loss_pct, 100.0 / 101.0, 1e-12);
    CHECK(ole_span_rank(v, n, order) == OLE_OK);
    CHECK(order[0] == 0 && order[1] == 1 && order[2] == 2);   /* loss first, then the lowest Fm - 3 sigma */
    NOTE("span 2: sigma %.6f N (closed form %.6f N)", v[1].s.std_N, 30 * sqrt(50.0 / 101.0));
    free(v);
}
