/* simd.h: compiler attributes and four-wide vector types for the streaming kernels (band.c, nvector_ops.c, integrate_newmark.c). */
#ifndef OLE_SIMD_H
#define OLE_SIMD_H

/* streaming kernels: built twice on x86-64 (baseline SSE2 and x86-64-v3: AVX2 + FMA), the
 * better one chosen at load time for the machine it runs on */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(OLE_NO_CLONES)
#define OLE_SIMD __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define OLE_SIMD
#endif

/* four rows at a time (GCC / Clang vector extension; two SSE2 halves on a baseline build);
 * the element alignment makes OLE_LD an unaligned load, OLE_ST an unaligned store */
typedef double ole_v4 __attribute__((vector_size(32), aligned(8)));
#define OLE_LD(p) (*(const ole_v4 *)(const void *)(p))
#define OLE_ST(p, v) (*(ole_v4 *)(void *)(p) = (v))

#endif
