/* The engine-loader view: load the shared library at run time (dlopen, or LoadLibrary on Windows),
 * resolve every KJ_API function of kj.h by name, check the version and ABI against the header, and run
 * a four-bar, linking nothing of ours.
 * Usage: kj_dlopen_test LIBRARY_PATH KJ_H_PATH */
#define _POSIX_C_SOURCE 200809L
#include "kinematic_joints/kj.h"

#include "check.h"
#include "dynamic_library.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static library_handle library;

static void* resolve(const char* name) {
    void* symbol = library_symbol(library, name);
    CHECK(symbol != NULL);
    return symbol;
}

/* Resolve a symbol into a function pointer; the object pointer to function pointer cast goes
 * through memcpy (ISO C). */
#define RESOLVE_INTO(function, name)                    \
    do {                                                \
        void* symbol_ = resolve(name);                  \
        memcpy(&(function), &symbol_, sizeof function); \
    } while (0)

/* Every "KJ_API ... kj_name(" in the header must resolve. */
static int resolve_every_declared_function(const char* header_path) {
    char line[1024];
    int declared = 0;
    FILE* header = fopen(header_path, "r");
    CHECK(header != NULL);
    if (header == NULL) return 0;
    while (fgets(line, sizeof line, header)) {
        const char* paren = strchr(line, '(');
        const char* start;
        char name[128];
        size_t n;
        if (strncmp(line, "KJ_API", 6) != 0 || paren == NULL) continue;
        /* The function name is the identifier right before the opening parenthesis. */
        start = paren;
        while (start > line && (start[-1] == '_' || (start[-1] >= 'a' && start[-1] <= 'z') || (start[-1] >= '0' && start[-1] <= '9')))
            --start;
        n = (size_t)(paren - start);
        if (n == 0 || n >= sizeof name) continue;
        memcpy(name, start, n);
        name[n] = '\0';
        ++declared;
        if (library_symbol(library, name) == NULL) {
            ++failed;
            fprintf(stderr, "%s did not resolve: %s\n", name, library_error());
        } else {
            ++passed;
        }
    }
    fclose(header);
    return declared;
}

typedef int32_t (*version_fn)(void);
typedef kj_status (*check_abi_fn)(int32_t);
typedef kj_status (*create_fn)(kj_mechanism_id*);
typedef kj_status (*destroy_fn)(kj_mechanism_id);
typedef kj_status (*body_init_fn)(kj_body_def*, uint32_t);
typedef kj_status (*add_body_fn)(kj_mechanism_id, const kj_body_def*, int32_t*);
typedef kj_status (*joint_init_fn)(kj_joint_def*, uint32_t);
typedef kj_status (*add_joint_fn)(kj_mechanism_id, const kj_joint_def*, int32_t*);
typedef kj_status (*set_drive_fn)(kj_mechanism_id, int32_t, double);
typedef kj_status (*solve_fn)(kj_mechanism_id, kj_solve_report*);
typedef kj_status (*get_pose_fn)(kj_mechanism_id, int32_t, kj_pose*);
typedef const char* (*message_fn)(void);
typedef kj_status (*batch_fn)(const kj_mechanism_id*, int32_t, int32_t, kj_solve_report*);
typedef kj_status (*shutdown_fn)(void);

/* The calls the runs below make, each resolved by name once. */
static struct {
    create_fn create;
    destroy_fn destroy;
    body_init_fn body_init;
    add_body_fn add_body;
    joint_init_fn joint_init;
    add_joint_fn add_joint;
    set_drive_fn set_drive;
    solve_fn solve;
    get_pose_fn get_pose;
    message_fn last_error;
    batch_fn batch;
    shutdown_fn shutdown;
} api;

static void resolve_calls(void) {
    RESOLVE_INTO(api.create, "kj_mechanism_create");
    RESOLVE_INTO(api.destroy, "kj_mechanism_destroy");
    RESOLVE_INTO(api.body_init, "kj_body_def_init");
    RESOLVE_INTO(api.add_body, "kj_mechanism_add_body");
    RESOLVE_INTO(api.joint_init, "kj_joint_def_init");
    RESOLVE_INTO(api.add_joint, "kj_mechanism_add_joint");
    RESOLVE_INTO(api.set_drive, "kj_joint_set_drive");
    RESOLVE_INTO(api.solve, "kj_mechanism_solve");
    RESOLVE_INTO(api.get_pose, "kj_body_get_pose");
    RESOLVE_INTO(api.last_error, "kj_last_error_message");
    RESOLVE_INTO(api.batch, "kj_solve_batch");
    RESOLVE_INTO(api.shutdown, "kj_shutdown");
}

/* A batch on two threads, then kj_shutdown, as a host does before it unloads the library (on Windows
 * a DLL cannot join its threads while it is unloaded). Each mechanism: one body on a driven revolute. */
static void run_threaded_batch_and_shut_down(void) {
    kj_mechanism_id ids[8];
    kj_solve_report reports[8];
    kj_body_def body;
    kj_joint_def joint;
    kj_pose pose;
    int32_t i, b, j;
    if (failed) return;
    for (i = 0; i < 8; ++i) {
        CHECK(api.create(&ids[i]) == KJ_OK);
        api.body_init(&body, sizeof body);
        CHECK(api.add_body(ids[i], &body, &b) == KJ_OK);
        api.joint_init(&joint, sizeof joint);
        joint.body_b = b;
        CHECK(api.add_joint(ids[i], &joint, &j) == KJ_OK);
        CHECK(api.set_drive(ids[i], j, 10.0 * i) == KJ_OK);
    }
    memset(reports, 0, sizeof reports);
    reports[0].struct_size = sizeof reports[0];
    CHECK(api.batch(ids, 8, 2, reports) == KJ_OK);
    for (i = 0; i < 8; ++i) {
        CHECK(reports[i].converged == 1);
        CHECK(api.get_pose(ids[i], 0, &pose) == KJ_OK);
        /* A rotation of 10 i deg about z: (0, 0, sin(5 i deg), cos(5 i deg)). */
        CHECK(fabs(pose.rotation.z - sin(5.0 * i * M_PI / 180)) < 1e-12);
    }
    CHECK(api.shutdown() == KJ_OK);
    for (i = 0; i < 8; ++i) CHECK(api.destroy(ids[i]) == KJ_OK);
}

static void run_fourbar(void) {
    const double a = 60, b = 180, c = 120, d = 200;
    const double ax = a * cos(M_PI / 3), ay = a * sin(M_PI / 3);
    /* B on the upper branch: |B - A| = b, |B - O4| = c. */
    const double ex = d - ax, ey = -ay, dist = sqrt(ex * ex + ey * ey);
    const double along = (b * b - c * c + dist * dist) / (2 * dist), across = sqrt(b * b - along * along);
    const double bx = ax + (ex * along - ey * across) / dist, by = ay + (ey * along + ex * across) / dist;
    const double rocker0 = atan2(by, bx - d);
    kj_mechanism_id m;
    kj_body_def body;
    kj_joint_def joint;
    int32_t crank, coupler, rocker, motor, k, sign = 1;
    double worst = 0;
    if (failed) return;
    CHECK(api.create(&m) == KJ_OK);
    api.body_init(&body, sizeof body);
    CHECK(api.add_body(m, &body, &crank) == KJ_OK);
    body.pose.position.x = ax;
    body.pose.position.y = ay;
    CHECK(api.add_body(m, &body, &coupler) == KJ_OK);
    body.pose.position.x = d;
    body.pose.position.y = 0;
    CHECK(api.add_body(m, &body, &rocker) == KJ_OK);
    api.joint_init(&joint, sizeof joint);
    joint.body_b = crank;
    joint.value_at_assembly = 60;
    CHECK(api.add_joint(m, &joint, &motor) == KJ_OK);
    joint.value_at_assembly = 0;
    joint.body_a = crank;
    joint.body_b = coupler;
    joint.anchor_a.x = ax;
    joint.anchor_a.y = ay;
    CHECK(api.add_joint(m, &joint, NULL) == KJ_OK);
    joint.body_a = coupler;
    joint.body_b = rocker;
    joint.anchor_a.x = bx - ax;
    joint.anchor_a.y = by - ay;
    joint.anchor_b.x = bx - d;
    joint.anchor_b.y = by;
    CHECK(api.add_joint(m, &joint, NULL) == KJ_OK);
    joint.body_a = KJ_WORLD;
    joint.anchor_a.x = d;
    joint.anchor_a.y = 0;
    joint.anchor_b.x = 0;
    joint.anchor_b.y = 0;
    CHECK(api.add_joint(m, &joint, NULL) == KJ_OK);
    for (k = 0; k <= 360; k += 10) {
        /* Freudenstein's equation for the rocker angle, on the branch of the assembled pose. */
        const double t2 = (60.0 + k) * M_PI / 180;
        const double k1 = d / a, k2 = d / c, k3 = (a * a - b * b + c * c + d * d) / (2 * a * c);
        const double A = cos(t2) - k1 - k2 * cos(t2) + k3, B = -2 * sin(t2), C = k1 - (k2 + 1) * cos(t2) + k3;
        const double plus = 2 * atan2(-B + sqrt(B * B - 4 * A * C), 2 * A), minus = 2 * atan2(-B - sqrt(B * B - 4 * A * C), 2 * A);
        kj_solve_report report;
        kj_pose pose;
        double angle, expected;
        CHECK(api.set_drive(m, motor, 60.0 + k) == KJ_OK);
        CHECK(api.solve(m, &report) == KJ_OK && report.converged == 1);
        CHECK(api.get_pose(m, rocker, &pose) == KJ_OK);
        angle = rocker0 + 2 * atan2(pose.rotation.z, pose.rotation.w);
        /* The root the assembled pose is on, chosen once and kept: the solve must stay on it. */
        if (k == 0) sign = fabs(remainder(rocker0 - plus, 2 * M_PI)) < fabs(remainder(rocker0 - minus, 2 * M_PI)) ? 1 : -1;
        expected = sign > 0 ? plus : minus;
        worst = fmax(worst, fabs(remainder(angle - expected, 2 * M_PI)));
    }
    CHECK(worst < 1e-8);
    CHECK(api.destroy(m) == KJ_OK);
    CHECK(api.destroy(m) == KJ_ERROR_INVALID_HANDLE);
    CHECK(strlen(api.last_error()) > 0);
}

int main(int argc, char** argv) {
    int declared;
    if (argc != 3) {
        fprintf(stderr, "usage: %s LIBRARY_PATH KJ_H_PATH\n", argv[0]);
        return 2;
    }
    library = library_open(argv[1]);
    if (library == NULL) {
        fprintf(stderr, "loading %s failed: %s\n0 passed, 1 failed\n", argv[1], library_error());
        return 1;
    }
    {
        version_fn version;
        check_abi_fn check_abi;
        RESOLVE_INTO(version, "kj_version_number");
        RESOLVE_INTO(check_abi, "kj_check_abi");
        if (version && check_abi) {
            CHECK(version() == KJ_VERSION_NUMBER);
            CHECK(check_abi(KJ_ABI_VERSION) == KJ_OK);
            CHECK(check_abi(KJ_ABI_VERSION + 1) == KJ_ERROR_ABI_MISMATCH);
        }
    }
    declared = resolve_every_declared_function(argv[2]);
    CHECK(declared >= 40);
    resolve_calls();
    run_fourbar();
    run_threaded_batch_and_shut_down();
    library_close(library);
    printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
