/* outside_pantograph.h: a pantograph written outside olesim, for the step API (olesim.h,
 * "stepping from outside"; examples/cosim.c, bench/step.c, tests/test_step.c).  A chain of
 * lumped masses, the head first: mass i on a spring k_i and a damper c_i to mass i + 1, the last
 * to the car roof; z from the static equilibrium (the static force balanced), up +; the contact
 * force F pushes the head down:
 *   M z'' + C z' + K z = e_0 (F0 - F),   F0 the static contact force,
 * stepped with the average-acceleration Newmark rule (beta 1/4, gamma 1/2) at the stepper's step h:
 *   (4/h^2 M + 2/h C + K) z1 = e_0 (F0 - F1) + M (4/h^2 z0 + 4/h v0 + a0) + C (2/h z0 + v0).
 * The end-of-step head displacement is affine in the end-of-step force, z1_head = z_free - c F1:
 * what a compliant head gives the stepper, which solves F1 with the catenary (no coupling lag). */
#ifndef OUTSIDE_PANTOGRAPH_H
#define OUTSIDE_PANTOGRAPH_H
#include <string.h>

#define OP_MAX 8
typedef struct {
    int n;                                   /* masses, the head first */
    double m[OP_MAX], k[OP_MAX], c[OP_MAX];  /* kg; N/m, N s/m from mass i to mass i + 1 (the last: to the roof) */
    double F0, h;                            /* static contact force (N), step (s) */
    double z[OP_MAX], v[OP_MAX], a[OP_MAX];  /* state: displacement (m), velocity, acceleration */
    double Ainv[OP_MAX][OP_MAX];             /* (4/h^2 M + 2/h C + K)^-1 */
} outside_panto;

/* the chain's stiffness (or damping) matrix from the per-link values s */
static void op_chain(int n, const double *s, double K[OP_MAX][OP_MAX])
{
    memset(K, 0, sizeof(double) * OP_MAX * OP_MAX);
    for (int i = 0; i < n; i++) {
        K[i][i] += s[i];
        if (i + 1 < n) { K[i + 1][i + 1] += s[i]; K[i][i + 1] -= s[i]; K[i + 1][i] -= s[i]; }
    }
}

/* at rest in the static equilibrium; 0, or -1 when the step matrix is singular */
static int op_init(outside_panto *p, int n, const double *m, const double *k, const double *c, double F0, double h)
{
    double K[OP_MAX][OP_MAX], C[OP_MAX][OP_MAX], A[OP_MAX][2 * OP_MAX];
    memset(p, 0, sizeof *p);
    p->n = n; p->F0 = F0; p->h = h;
    memcpy(p->m, m, sizeof(double) * (size_t)n);
    memcpy(p->k, k, sizeof(double) * (size_t)n);
    memcpy(p->c, c, sizeof(double) * (size_t)n);
    op_chain(n, k, K);
    op_chain(n, c, C);
    for (int i = 0; i < n; i++)            /* [A | I], Gauss-Jordan with partial pivoting */
        for (int j = 0; j < 2 * n; j++)
            A[i][j] = j < n ? (i == j ? 4 * m[i] / (h * h) : 0) + 2 * C[i][j] / h + K[i][j] : (j - n == i);
    for (int col = 0; col < n; col++) {
        int piv = col;
        for (int i = col + 1; i < n; i++) if ((A[i][col] < 0 ? -A[i][col] : A[i][col]) > (A[piv][col] < 0 ? -A[piv][col] : A[piv][col])) piv = i;
        if (A[piv][col] == 0) return -1;
        for (int j = 0; j < 2 * n; j++) { double t = A[col][j]; A[col][j] = A[piv][j]; A[piv][j] = t; }
        for (int i = 0; i < n; i++) {
            if (i == col) continue;
            double f = A[i][col] / A[col][col];
            for (int j = 0; j < 2 * n; j++) A[i][j] -= f * A[col][j];
        }
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) p->Ainv[i][j] = A[i][n + j] / A[i][i];
    return 0;
}

/* the end-of-step displacements for an end-of-step contact force F */
static void op_solve(const outside_panto *p, double F, double *z1)
{
    double b[OP_MAX], C[OP_MAX][OP_MAX], h = p->h;
    op_chain(p->n, p->c, C);
    for (int i = 0; i < p->n; i++) {
        b[i] = (i == 0 ? p->F0 - F : 0) + p->m[i] * (4 * p->z[i] / (h * h) + 4 * p->v[i] / h + p->a[i]);
        for (int j = 0; j < p->n; j++) b[i] += C[i][j] * (2 * p->z[j] / h + p->v[j]);
    }
    for (int i = 0; i < p->n; i++) {
        z1[i] = 0;
        for (int j = 0; j < p->n; j++) z1[i] += p->Ainv[i][j] * b[j];
    }
}

/* the head at the step's end were the end-of-step force 0 (z, its velocity) and its compliance dz / dF (> 0) */
static void op_predict(const outside_panto *p, double *z_free, double *zd_free, double *compliance)
{
    double z1[OP_MAX];
    op_solve(p, 0.0, z1);
    *z_free = z1[0];
    *zd_free = 2 * (z1[0] - p->z[0]) / p->h - p->v[0];
    *compliance = p->Ainv[0][0];
}

/* the step taken with the end-of-step contact force F: the new state */
static void op_step(outside_panto *p, double F)
{
    double z1[OP_MAX], h = p->h;
    op_solve(p, F, z1);
    for (int i = 0; i < p->n; i++) {
        double a1 = 4 * (z1[i] - p->z[i]) / (h * h) - 4 * p->v[i] / h - p->a[i];
        p->v[i] += 0.5 * h * (p->a[i] + a1);
        p->a[i] = a1;
        p->z[i] = z1[i];
    }
}
#endif
