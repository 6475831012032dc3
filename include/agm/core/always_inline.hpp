#pragma once
// Forced inlining for the few functions on the hot paths of insertion whose calls g++ 12 left
// out of line, where each call cost its callers' loops a measured share (bench/README.md):
// AGM_ALWAYS_INLINE for a function (it says 'inline'), AGM_LAMBDA_INLINE for a lambda's body
// and AGM_MEMBER_INLINE for a member function defined in its class (inline already).

#if defined(__GNUC__)
#define AGM_ALWAYS_INLINE inline __attribute__((always_inline))
#define AGM_LAMBDA_INLINE __attribute__((always_inline))
#define AGM_MEMBER_INLINE __attribute__((always_inline))
#else
#define AGM_ALWAYS_INLINE inline
#define AGM_LAMBDA_INLINE
#define AGM_MEMBER_INLINE
#endif
