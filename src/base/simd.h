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

/* elementwise kernels of the component-mode passes: a third build for x86-64-v4 (AVX-512), where the
 * same operations on eight elements at once give the same values (no contraction: each element's
 * operations and their order are the source's) */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(OLE_NO_CLONES)
#define OLE_SIMD8 __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define OLE_SIMD8
#endif

/* four rows at a time (GCC / Clang vector extension; two SSE2 halves on a baseline build);
 * the element alignment makes OLE_LD an unaligned load, OLE_ST an unaligned store */
typedef double ole_v4 __attribute__((vector_size(32), aligned(8)));
#define OLE_LD(p) (*(const ole_v4 *)(const void *)(p))
#define OLE_ST(p, v) (*(ole_v4 *)(void *)(p) = (v))
typedef double ole_v8 __attribute__((vector_size(64), aligned(8)));
#define OLE_LD8(p) (*(const ole_v8 *)(const void *)(p))
#define OLE_ST8(p, v) (*(ole_v8 *)(void *)(p) = (v))

#endif
