#pragma once
// Whether this test binary is built with AddressSanitizer (scripts/test.sh's second suite).
// Brute-force comparisons there run on fewer random cases: the sanitizers look for memory and
// undefined-behaviour errors, which a few cases reach as well as many, and the references
// (Eigen-heavy, barely inlined when instrumented) run 50-100x slower than in Release.

namespace agm::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace agm::test
