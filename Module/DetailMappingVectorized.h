// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// DETAILMAPPING_VECTORIZED marks a function whose loops are vectorized: on x86-64 Linux
// with GCC it is also compiled for AVX2, picked at run time. Without FMA the results are
// the same. DETAILMAPPING_VECTORIZED_INLINE marks a helper with such loops that is always
// inlined, so that it is compiled for the target of each caller.
#ifndef DetailMappingVectorized_h
#define DetailMappingVectorized_h

#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__) && !defined(__clang__)
#define DETAILMAPPING_VECTORIZED __attribute__((target_clones("avx2", "default")))
#define DETAILMAPPING_VECTORIZED_INLINE inline __attribute__((always_inline))
#else
#define DETAILMAPPING_VECTORIZED
#define DETAILMAPPING_VECTORIZED_INLINE inline
#endif

#endif
