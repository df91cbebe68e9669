/* Prints the C side of every ABI struct: "struct size N" and "struct.field offset N" lines, which the
 * binding tests (C#, Python) compare with their own declarations. */
#include "kinematic_joints/kj.h"

#include <stddef.h>
#include <stdio.h>

#define SIZE(type) printf(#type " size %u\n", (unsigned)sizeof(type))
#define FIELD(type, field) printf(#type "." #field " offset %u\n", (unsigned)offsetof(type, field))

int main(void) {
    SIZE(kj_vec3);
    FIELD(kj_vec3, x);
    FIELD(kj_vec3, y);
    FIELD(kj_vec3, z);
    SIZE(kj_quat);
    FIELD(kj_quat, x);
    FIELD(kj_quat, y);
    FIELD(kj_quat, z);
    FIELD(kj_quat, w);
    SIZE(kj_pose);
    FIELD(kj_pose, position);
    FIELD(kj_pose, rotation);
    SIZE(kj_body_def);
    FIELD(kj_body_def, struct_size);
    FIELD(kj_body_def, internal_cookie);
    FIELD(kj_body_def, name);
    FIELD(kj_body_def, pose);
    FIELD(kj_body_def, fixed);
    SIZE(kj_joint_def);
    FIELD(kj_joint_def, struct_size);
    FIELD(kj_joint_def, internal_cookie);
    FIELD(kj_joint_def, name);
    FIELD(kj_joint_def, type);
    FIELD(kj_joint_def, body_a);
    FIELD(kj_joint_def, body_b);
    FIELD(kj_joint_def, use_limits);
    FIELD(kj_joint_def, anchor_a);
    FIELD(kj_joint_def, anchor_b);
    FIELD(kj_joint_def, axis_a);
    FIELD(kj_joint_def, axis_b);
    FIELD(kj_joint_def, lower_limit);
    FIELD(kj_joint_def, upper_limit);
    FIELD(kj_joint_def, value_at_assembly);
    SIZE(kj_solver_settings);
    FIELD(kj_solver_settings, struct_size);
    FIELD(kj_solver_settings, internal_cookie);
    FIELD(kj_solver_settings, max_iterations);
    FIELD(kj_solver_settings, max_substeps);
    FIELD(kj_solver_settings, damping);
    FIELD(kj_solver_settings, tolerance_mm);
    FIELD(kj_solver_settings, length_scale_mm);
    FIELD(kj_solver_settings, max_drive_step_deg);
    FIELD(kj_solver_settings, max_drive_step_mm);
    FIELD(kj_solver_settings, use_dense_backend);
    FIELD(kj_solver_settings, linear_backend);
    SIZE(kj_solve_report);
    FIELD(kj_solve_report, struct_size);
    FIELD(kj_solve_report, converged);
    FIELD(kj_solve_report, termination);
    FIELD(kj_solve_report, iterations);
    FIELD(kj_solve_report, factorizations);
    FIELD(kj_solve_report, substeps);
    FIELD(kj_solve_report, active_limit_count);
    FIELD(kj_solve_report, clamped_drive_count);
    FIELD(kj_solve_report, worst_joint);
    FIELD(kj_solve_report, residual_mm);
    FIELD(kj_solve_report, structural_residual_mm);
    FIELD(kj_solve_report, drive_residual_mm);
    FIELD(kj_solve_report, solve_time_ms);
    FIELD(kj_solve_report, singularity_measure);
    FIELD(kj_solve_report, reachable);
    FIELD(kj_solve_report, target_count);
    FIELD(kj_solve_report, target_distance_mm);
    FIELD(kj_solve_report, structural_position_mm);
    FIELD(kj_solve_report, structural_angle_deg);
    FIELD(kj_solve_report, drive_position_mm);
    FIELD(kj_solve_report, drive_angle_deg);
    SIZE(kj_assembly_report);
    FIELD(kj_assembly_report, struct_size);
    FIELD(kj_assembly_report, closed);
    FIELD(kj_assembly_report, group_count);
    FIELD(kj_assembly_report, open_group_count);
    FIELD(kj_assembly_report, starts);
    FIELD(kj_assembly_report, iterations);
    FIELD(kj_assembly_report, unsearched_group_count);
    FIELD(kj_assembly_report, residual_mm);
    SIZE(kj_joint_state);
    FIELD(kj_joint_state, struct_size);
    FIELD(kj_joint_state, type);
    FIELD(kj_joint_state, driven);
    FIELD(kj_joint_state, drive_clamped);
    FIELD(kj_joint_state, limit_active);
    FIELD(kj_joint_state, coordinate_count);
    FIELD(kj_joint_state, value);
    FIELD(kj_joint_state, drive_request);
    FIELD(kj_joint_state, drive_target);
    FIELD(kj_joint_state, coordinates);
    SIZE(kj_validation_report);
    FIELD(kj_validation_report, struct_size);
    FIELD(kj_validation_report, body_count);
    FIELD(kj_validation_report, moving_body_count);
    FIELD(kj_validation_report, joint_count);
    FIELD(kj_validation_report, drive_count);
    FIELD(kj_validation_report, loop_count);
    FIELD(kj_validation_report, grubler_dof);
    FIELD(kj_validation_report, mobility);
    FIELD(kj_validation_report, redundant_constraints);
    FIELD(kj_validation_report, undriven_dof);
    FIELD(kj_validation_report, message_count);
    FIELD(kj_validation_report, error_count);
    FIELD(kj_validation_report, warning_count);
    SIZE(kj_message);
    FIELD(kj_message, struct_size);
    FIELD(kj_message, code);
    FIELD(kj_message, severity);
    FIELD(kj_message, body);
    FIELD(kj_message, joint);
    FIELD(kj_message, text);
    return 0;
}
