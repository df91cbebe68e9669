/* The native side of bench/managed/run.sh: delta19 driven along the trajectory every managed bench
   shares (trajectory.h), through kj.h alone, as the C# and Python benches do through their bindings.
   Prints one line per case: "native CASE median_us p99_us". Usage: kj_managed_native DELTA19_JSON */
#define _POSIX_C_SOURCE 199309L /* clock_gettime under -std=c99 */
#include "kinematic_joints/kj.h"
#include "trajectory.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_us(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e6 + (double)t.tv_nsec * 1e-3;
}

static int compare(const void* a, const void* b) {
    const double x = *(const double*)a, y = *(const double*)b;
    return (x > y) - (x < y);
}

static void report(const char* name, double* samples, int count) {
    qsort(samples, (size_t)count, sizeof(double), compare);
    printf("native %s %.3f %.3f\n", name, samples[count / 2], samples[(int)(0.99 * (count - 1))]);
}

static void check(kj_status status, const char* what) {
    if (status != KJ_OK) {
        fprintf(stderr, "%s: %s\n", what, kj_last_error_message());
        exit(1);
    }
}

static char* read_file(const char* path, size_t* length) {
    FILE* f = fopen(path, "rb");
    if (!f) {
        perror(path);
        exit(1);
    }
    fseek(f, 0, SEEK_END);
    *length = (size_t)ftell(f);
    fseek(f, 0, SEEK_SET);
    char* text = malloc(*length);
    if (!text || fread(text, 1, *length, f) != *length) exit(1);
    fclose(f);
    return text;
}

typedef struct {
    kj_mechanism_id id;
    int32_t joints[KJM_DRIVES];
    double start[KJM_DRIVES];
} delta;

static void load(delta* d, const char* text, size_t length) {
    char error[256];
    check(kj_mechanism_load_json(text, length, &d->id, error, sizeof error), "load");
    int32_t count = 0;
    check(kj_mechanism_get_active_joints(d->id, d->joints, KJM_DRIVES, &count), "active joints");
    if (count != KJM_DRIVES) exit(1);
    for (int i = 0; i < KJM_DRIVES; ++i) check(kj_joint_get_value(d->id, d->joints[i], &d->start[i]), "value");
}

static void set_drives(const delta* d, int step, int phase) {
    double values[KJM_DRIVES];
    for (int i = 0; i < KJM_DRIVES; ++i) values[i] = d->start[i] + kjm_drive_offset(i, step, phase);
    check(kj_mechanism_set_drive_values(d->id, d->joints, values, KJM_DRIVES), "drives");
}

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: kj_managed_native DELTA19_JSON\n");
        return 2;
    }
    size_t length = 0;
    char* text = read_file(argv[1], &length);
    static double samples[KJM_STEPS];

    delta one;
    load(&one, text, length);
    kj_solve_report r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    for (int k = 0; k < KJM_WARMUP + KJM_STEPS; ++k) {
        const double t0 = now_us();
        set_drives(&one, k, 0);
        check(kj_mechanism_solve(one.id, &r), "solve");
        if (k >= KJM_WARMUP) samples[k - KJM_WARMUP] = now_us() - t0;
    }
    report("delta19_step", samples, KJM_STEPS);

    static delta many[KJM_BATCH];
    static kj_mechanism_id ids[KJM_BATCH];
    static kj_solve_report reports[KJM_BATCH];
    static kj_pose poses[KJM_BATCH][32];
    for (int m = 0; m < KJM_BATCH; ++m) {
        load(&many[m], text, length);
        ids[m] = many[m].id;
    }
    reports[0].struct_size = sizeof reports[0];
    for (int threads = 1; threads <= 2; ++threads) {
        for (int k = 0; k < KJM_BATCH_WARMUP + KJM_BATCH_STEPS; ++k) {
            const double t0 = now_us();
            for (int m = 0; m < KJM_BATCH; ++m) set_drives(&many[m], k, m);
            check(kj_solve_batch(ids, KJM_BATCH, threads, reports), "batch");
            for (int m = 0; m < KJM_BATCH; ++m) {
                int32_t written = 0;
                check(kj_mechanism_get_body_poses(ids[m], poses[m], 32, &written), "poses");
            }
            if (k >= KJM_BATCH_WARMUP) samples[k - KJM_BATCH_WARMUP] = now_us() - t0;
        }
        report(threads == 1 ? "batch100_1_thread" : "batch100_2_threads", samples, KJM_BATCH_STEPS);
    }
    free(text);
    return 0;
}
