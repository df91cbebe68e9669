/* A minimal check counter for the plain-C tests; each prints "N passed, N failed" at the end.
 * Define CHECK_CONTEXT() (a const char*) before including, for extra words on a failure. */
#ifndef KJ_TESTS_CHECK_H
#define KJ_TESTS_CHECK_H

#include <stdio.h>

#ifndef CHECK_CONTEXT
#define CHECK_CONTEXT() ""
#endif

static int passed = 0, failed = 0;

#define CHECK(cond)                                                                                      \
    do {                                                                                                 \
        if (cond) {                                                                                      \
            ++passed;                                                                                    \
        } else {                                                                                         \
            ++failed;                                                                                    \
            fprintf(stderr, "%s:%d: check failed: %s %s\n", __FILE__, __LINE__, #cond, CHECK_CONTEXT()); \
        }                                                                                                \
    } while (0)

#endif
