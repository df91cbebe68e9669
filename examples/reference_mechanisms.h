/* The reference mechanisms of docs/reference-mechanisms.md, built through the C API alone.
 * Shared by the demo, the C tests and the GoogleTest suite so that all measure the same geometry. */
#ifndef KJ_REFERENCE_MECHANISMS_H
#define KJ_REFERENCE_MECHANISMS_H

#include "kinematic_joints/kj.h"

#ifdef __cplusplus
extern "C" {
#endif

/* delta19 parameters (mm, deg). */
#define KJREF_DELTA_BASE_RADIUS 200.0
#define KJREF_DELTA_ARM_LENGTH 350.0
#define KJREF_DELTA_ARM_ANGLE_DEG 30.0
#define KJREF_DELTA_ROD_LENGTH 800.0
#define KJREF_DELTA_HALF_ROD_SPACING 40.0
#define KJREF_DELTA_PLATFORM_RADIUS 60.0

typedef struct kjref_delta19 {
    int32_t base, platform, tele_outer, tele_inner, tcp;
    int32_t arm[3];
    int32_t rod[3][2];
    int32_t motor[3];
    int32_t upper[3][2]; /* universal, arm -> rod */
    int32_t lower[3][2]; /* spherical, rod -> platform */
    int32_t tele_top, tele_slide, tele_bottom, tcp_rot;
    double platform_z; /* assembled platform centre height */
} kjref_delta19;

/* Builds delta19 into an empty mechanism; drives motor_i and tcp_rot at 0. */
kj_status kjref_build_delta19(kj_mechanism_id mechanism, kjref_delta19* out);
/* The forward trajectory at step k: motor angles (deg) and tcp_rot (deg). */
void kjref_delta19_forward_step(int32_t k, double phase, double motors_deg[3], double* tcp_deg);
/* delta19's drives set to step k of that trajectory (the motor angles into motors_deg unless it is
   NULL): the first failing status, or KJ_OK. */
kj_status kjref_delta19_drive_step(kj_mechanism_id mechanism, const kjref_delta19* delta, int32_t k, double phase, double motors_deg[3]);

/* fourbar: O2 = 0, O4 = (200,0,0), crank 60, coupler 180, rocker 120, crank at 60 deg.
 * The crank and rocker joints report absolute angles from +x (value_at_assembly). */
#define KJREF_FOURBAR_GROUND 200.0
#define KJREF_FOURBAR_CRANK 60.0
#define KJREF_FOURBAR_COUPLER 180.0
#define KJREF_FOURBAR_ROCKER 120.0
typedef struct kjref_fourbar {
    int32_t frame, crank, coupler, rocker;
    int32_t ground_crank, crank_coupler, coupler_rocker, rocker_ground;
    double rocker_angle_deg; /* assembled rocker angle */
} kjref_fourbar;
/* open_branch = 1: coupler-rocker joint above the line O2-O4 (y > 0); 0: the crossed branch. */
kj_status kjref_build_fourbar(kj_mechanism_id mechanism, int32_t open_branch, kjref_fourbar* out);

/* slidercrank: crank 50 about z at the origin, rod 150, slider on x; crank assembled at 90 deg.
 * The crank reports its absolute angle, the slider its absolute x. */
#define KJREF_SLIDER_CRANK 50.0
#define KJREF_SLIDER_ROD 150.0
typedef struct kjref_slidercrank {
    int32_t frame, crank, rod, slider;
    int32_t ground_crank, crank_rod, rod_slider, slider_track;
} kjref_slidercrank;
kj_status kjref_build_slidercrank(kj_mechanism_id mechanism, kjref_slidercrank* out);

/* gripper: plunger driven along z from 30 (reports absolute z), links 50, jaws on x (absolute x). */
#define KJREF_GRIPPER_LINK 50.0
typedef struct kjref_gripper {
    int32_t base, plunger, link_left, link_right, jaw_left, jaw_right;
    int32_t plunger_slide, jaw_left_slide, jaw_right_slide;
} kjref_gripper;
kj_status kjref_build_gripper(kj_mechanism_id mechanism, kjref_gripper* out);

/* scissor_N: bars of 1000 assembled at 30 deg; the bottom slide reports the span between the bottom bar ends. */
#define KJREF_SCISSOR_BAR 1000.0
#define KJREF_SCISSOR_ANGLE_DEG 30.0
typedef struct kjref_scissor {
    int32_t stages;
    int32_t frame, platform, bottom_slider, top_slider;
    int32_t span_drive; /* prismatic frame -> bottom slider */
} kjref_scissor;
kj_status kjref_build_scissor(kj_mechanism_id mechanism, int32_t stages, kjref_scissor* out);

#ifdef __cplusplus
}
#endif

#endif
