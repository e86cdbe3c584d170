// LPS_VECTORISED marks a hot loop that is compiled twice, for AVX2 and for the baseline x86-64 the package is built
// for, the CPU picking one when the library loads (GCC's function multiversioning, target_clones, which needs
// glibc's ifunc); elsewhere it is compiled once. AVX2 without FMA: a fused multiply-add rounds once where the
// baseline rounds twice, so with FMA the results would depend on the CPU; without it the wider code gives the
// baseline's results bit for bit (none of these loops is a reduction that vectorising would reorder). That holds as
// the project builds (no -march): flags that enable FMA for the whole build let GCC fuse multiply-adds everywhere.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && defined(__GLIBC__) &&     \
  !defined(LPS_NO_MULTIVERSIONING)
#define LPS_VECTORISED __attribute__((target_clones("avx2", "default")))
#else
#define LPS_VECTORISED
#endif
