#pragma once

#include <cstdio>
#include <cstdlib>

/// Fails the current fuzz input: prints what broke and aborts, which libFuzzer (and the replay
/// driver under ctest) reports as a crash with the input that caused it.
#define FEINT_FUZZ_CHECK(condition, what)                                                   \
    do {                                                                                    \
        if (!(condition)) {                                                                 \
            std::fprintf(stderr, "%s:%d: fuzz check failed: %s (%s)\n", __FILE__, __LINE__, \
                         #condition, what);                                                 \
            std::abort();                                                                   \
        }                                                                                   \
    } while (false)
