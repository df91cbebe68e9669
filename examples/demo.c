/* The main job: delta19 built in, its validation report, then 1000 steps of its forward trajectory. */
#include "reference_mechanisms.h"

#include <stdio.h>
#include <stdlib.h>

#define CHECK(call)                                                             \
    do {                                                                        \
        kj_status status_ = (call);                                             \
        if (status_ != KJ_OK) {                                                 \
            fprintf(stderr, "%s failed: %s\n", #call, kj_last_error_message()); \
            exit(1);                                                            \
        }                                                                       \
    } while (0)

static const char* severity_name(int32_t severity) {
    return severity == KJ_SEVERITY_ERROR ? "error" : severity == KJ_SEVERITY_WARNING ? "warning" : "info";
}

int main(int argc, char** argv) {
    const int steps = argc > 1 ? atoi(argv[1]) : 1000;
    kj_mechanism_id m;
    kjref_delta19 delta;
    kj_validation_report validation;
    kj_solve_report report;
    int32_t i, k, converged = 0;
    double worst_residual = 0.0, total_ms = 0.0, max_ms = 0.0;
    long total_iterations = 0;

    CHECK(kj_check_abi(KJ_ABI_VERSION));
    validation.struct_size = sizeof validation; /* every field this header knows */
    report.struct_size = sizeof report;
    printf("kinematic-joints %s — delta19 demo\n\n", kj_version_string());
    CHECK(kj_mechanism_create(&m));
    CHECK(kjref_build_delta19(m, &delta));
    CHECK(kj_mechanism_validate(m, &validation));
    printf("Validation\n");
    printf("  bodies %d (moving %d), joints %d, drives %d, independent loops %d\n", validation.body_count, validation.moving_body_count,
           validation.joint_count, validation.drive_count, validation.loop_count);
    printf("  Grubler-Kutzbach DOF %d, true mobility %d, redundant constraints %d, undriven DOF %d\n", validation.grubler_dof,
           validation.mobility, validation.redundant_constraints, validation.undriven_dof);
    for (i = 0; i < validation.message_count; ++i) {
        kj_message msg;
        CHECK(kj_mechanism_get_message(m, i, &msg));
        printf("  [%s %d] %s\n", severity_name(msg.severity), msg.code, msg.text);
    }

    printf("\nForward trajectory: motor_i = 20 sin(2 pi k/200 + 2 pi i/3), tcp_rot = 90 sin(2 pi k/400)\n");
    printf("%6s %10s %12s %12s %10s %8s %10s\n", "step", "result", "residual_mm", "platform_z", "iters", "factor", "time_ms");
    for (k = 0; k < steps; ++k) {
        double motors[3], tcp;
        kj_pose platform;
        kjref_delta19_forward_step(k, 0.0, motors, &tcp);
        for (i = 0; i < 3; ++i) CHECK(kj_joint_set_drive(m, delta.motor[i], motors[i]));
        CHECK(kj_joint_set_drive(m, delta.tcp_rot, tcp));
        CHECK(kj_mechanism_solve(m, &report));
        CHECK(kj_body_get_pose(m, delta.platform, &platform));
        converged += report.converged;
        total_iterations += report.iterations;
        total_ms += report.solve_time_ms;
        if (report.solve_time_ms > max_ms) max_ms = report.solve_time_ms;
        if (report.residual_mm > worst_residual) worst_residual = report.residual_mm;
        if (k % 50 == 0 || k == steps - 1 || !report.converged) {
            printf("%6d %10s %12.3e %12.6f %10d %8d %10.4f\n", k, kj_termination_string(report.termination), report.residual_mm,
                   platform.position.z, report.iterations, report.factorizations, report.solve_time_ms);
        }
    }
    printf(
        "\n%d of %d steps converged; largest residual %.3e mm; mean %.2f iterations; "
        "solve time mean %.4f ms, max %.4f ms\n",
        converged, steps, worst_residual, steps ? (double)total_iterations / steps : 0.0, steps ? total_ms / steps : 0.0, max_ms);
    CHECK(kj_mechanism_destroy(m));
    return converged == steps ? 0 : 2;
}
