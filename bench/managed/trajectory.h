/* The trajectory every managed bench drives delta19 along (bench/managed: native_steps.c,
   ManagedBench.cs and managed_bench.py write the same formula): drive i of mechanism `phase` at
   step k is its value at load plus this offset (deg; the fourth drive is the tool's turn). */
#pragma once

#include <math.h>

enum { KJM_DRIVES = 4, KJM_WARMUP = 200, KJM_STEPS = 2000, KJM_BATCH = 100, KJM_BATCH_WARMUP = 10, KJM_BATCH_STEPS = 200 };

static inline double kjm_drive_offset(int drive, int step, int phase) {
    const double turn = 6.283185307179586;
    if (drive == 3) return 90.0 * sin(turn * step / 400.0 + 0.1 * phase);
    return 20.0 * sin(turn * step / 200.0 + turn * drive / 3.0 + 0.1 * phase);
}
