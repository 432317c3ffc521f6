/* nvector_ops.c: plain-loop replacements for the serial N_Vector kernels the
 * integrators call most (weighted RMS norm, linear sums and combinations).
 * Debian's generic kernels measured several times slower than these loops
 * (perf: N_VWSqrSumLocal_Serial took 38 % of an IDA run).  The weighted sum of
 * squares keeps eight partial sums (a single running sum waits on each add, and
 * the compiler may not reorder it), so its last bits differ from a plain loop's;
 * a linear combination is one pass over all its vectors.  ole_nvector_fast()
 * installs them on a serial vector; clones made by the integrator inherit the table. */
#include <math.h>
#include <nvector/nvector_serial.h>
#include "numeric/nvector_ops.h"
#include "base/simd.h"

#define LEN(v) NV_LENGTH_S(v)
#define DAT(v) NV_DATA_S(v)

OLE_SIMD static realtype wsqrsum(N_Vector x, N_Vector w)
{
    const realtype *a = DAT(x), *b = DAT(w);
    realtype s[8] = { 0 }, t = 0;
    sunindextype n = LEN(x), i = 0;
    for (; i + 8 <= n; i += 8)
        for (int k = 0; k < 8; k++) { realtype p = a[i + k] * b[i + k]; s[k] += p * p; }
    for (; i < n; i++) { realtype p = a[i] * b[i]; t += p * p; }
    return ((s[0] + s[4]) + (s[1] + s[5])) + ((s[2] + s[6]) + (s[3] + s[7])) + t;
}

static realtype wrmsnorm(N_Vector x, N_Vector w) { return sqrt(wsqrsum(x, w) / (realtype)LEN(x)); }

OLE_SIMD static realtype maxnorm(N_Vector x)
{
    const realtype *a = DAT(x);
    realtype m = 0;
    for (sunindextype i = 0, n = LEN(x); i < n; i++) m = fmax(m, fabs(a[i]));
    return m;
}

OLE_SIMD static void linearsum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z)
{
    const realtype *xd = DAT(x), *yd = DAT(y);
    realtype *zd = DAT(z);
    for (sunindextype i = 0, n = LEN(x); i < n; i++) zd[i] = a * xd[i] + b * yd[i];
}

OLE_SIMD static void scale(realtype c, N_Vector x, N_Vector z)
{
    const realtype *xd = DAT(x);
    realtype *zd = DAT(z);
    for (sunindextype i = 0, n = LEN(x); i < n; i++) zd[i] = c * xd[i];
}

OLE_SIMD static void vconst(realtype c, N_Vector z)
{
    realtype *zd = DAT(z);
    for (sunindextype i = 0, n = LEN(z); i < n; i++) zd[i] = c;
}

/* z = sum_k c_k X_k, four vectors per pass (z may be X[0]) */
OLE_SIMD static int linearcombination(int nv, realtype *c, N_Vector *X, N_Vector z)
{
    realtype *zd = DAT(z);
    sunindextype n = LEN(z);
    int k = 0;
    if (nv >= 4) {
        const realtype *x0 = DAT(X[0]), *x1 = DAT(X[1]), *x2 = DAT(X[2]), *x3 = DAT(X[3]);
        realtype c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3];
        for (sunindextype i = 0; i < n; i++) zd[i] = c0 * x0[i] + c1 * x1[i] + c2 * x2[i] + c3 * x3[i];
        k = 4;
    } else if (nv >= 2) {
        const realtype *x0 = DAT(X[0]), *x1 = DAT(X[1]);
        realtype c0 = c[0], c1 = c[1];
        for (sunindextype i = 0; i < n; i++) zd[i] = c0 * x0[i] + c1 * x1[i];
        k = 2;
    } else {
        scale(c[0], X[0], z);
        k = 1;
    }
    for (; k + 2 <= nv; k += 2) {
        const realtype *x0 = DAT(X[k]), *x1 = DAT(X[k + 1]);
        realtype c0 = c[k], c1 = c[k + 1];
        for (sunindextype i = 0; i < n; i++) zd[i] += c0 * x0[i] + c1 * x1[i];
    }
    for (; k < nv; k++) {
        const realtype *xd = DAT(X[k]);
        realtype ck = c[k];
        for (sunindextype i = 0; i < n; i++) zd[i] += ck * xd[i];
    }
    return 0;
}

OLE_SIMD static int scaleaddmulti(int nv, realtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    const realtype *xd = DAT(x);
    sunindextype n = LEN(x);
    for (int k = 0; k < nv; k++) {
        const realtype *yd = DAT(Y[k]);
        realtype *zd = DAT(Z[k]), ak = a[k];
        for (sunindextype i = 0; i < n; i++) zd[i] = ak * xd[i] + yd[i];
    }
    return 0;
}

void ole_nvector_fast(N_Vector v)
{
    v->ops->nvwsqrsumlocal = wsqrsum;
    v->ops->nvwrmsnorm = wrmsnorm;
    v->ops->nvmaxnorm = maxnorm;
    v->ops->nvlinearsum = linearsum;
    v->ops->nvscale = scale;
    v->ops->nvconst = vconst;
    v->ops->nvlinearcombination = linearcombination;
    v->ops->nvscaleaddmulti = scaleaddmulti;
}

OLE_SIMD int ole_nvector_ewt(N_Vector y, N_Vector ewt, double rtol, const double *atol)
{
    const realtype *yv = DAT(y);
    realtype *w = DAT(ewt);
    int bad = 0;
    for (sunindextype i = 0, n = LEN(y); i < n; i++) {
        realtype d = rtol * fabs(yv[i]) + atol[i];
        bad |= !(d > 0);
        w[i] = 1.0 / d;
    }
    return bad ? -1 : 0;
}
