// LPS_VECTORISED marks a hot loop that is compiled twice, for AVX2 and for the baseline x86-64 the package is built
// for, the CPU picking one when the library loads (GCC's function multiversioning, target_clones); elsewhere it is
// compiled once. AVX2 without FMA: a fused multiply-add rounds once where the baseline rounds twice, so with FMA the
// results would depend on the CPU; without it the wider code gives the baseline's results bit for bit (none of these
// loops is a reduction that vectorising would reorder).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) &&                           \
  !defined(LPS_NO_MULTIVERSIONING)
#define LPS_VECTORISED __attribute__((target_clones("avx2", "default")))
#else
#define LPS_VECTORISED
#endif
