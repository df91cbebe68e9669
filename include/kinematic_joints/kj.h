/*
 * kinematic-joints: exact kinematic solver for closed chains, flat C99 ABI.
 * SPDX-License-Identifier: Apache-2.0
 *
 * Conventions
 * - Units: millimetres and degrees at this boundary; quaternions are (x, y, z, w), unit length.
 * - Frames: right-handed; anchors and axes of a joint are given in each body's local frame.
 *   A revolute value is the right-hand rotation of body B relative to body A about the joint axis;
 *   a prismatic value is the displacement of B's anchor from A's along the axis. The pose in which a
 *   joint is added is its value `value_at_assembly` (0 by default).
 * - Every call returns a kj_status (KJ_OK = 0). A failed call changes nothing and leaves a message
 *   for kj_last_error_message(). Not converging is a result (see kj_solve_report), not an error.
 * - Threading: distinct mechanisms may be used from different threads at once; one mechanism from
 *   one thread at a time. kj_mechanism_destroy refuses (KJ_ERROR_INVALID_STATE) while another
 *   thread's call is using the mechanism.
 * - Input structs begin with struct_size and must be filled by their kj_<type>_init() first.
 * - Output structs begin with struct_size too: set it to sizeof before the call; the library writes
 *   only as many bytes as a struct of that size holds (0 or an unknown value: the struct's first
 *   release) and sets it to the bytes written.
 */
#ifndef KINEMATIC_JOINTS_KJ_H
#define KINEMATIC_JOINTS_KJ_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#if defined(KJ_BUILDING_LIBRARY)
#define KJ_API __declspec(dllexport)
#else
#define KJ_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define KJ_API __attribute__((visibility("default")))
#else
#define KJ_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Versions ------------------------------------------------------------------------------ */
#define KJ_VERSION_MAJOR 0
#define KJ_VERSION_MINOR 1
#define KJ_VERSION_PATCH 0
#define KJ_VERSION_NUMBER (KJ_VERSION_MAJOR * 10000 + KJ_VERSION_MINOR * 100 + KJ_VERSION_PATCH)
/* Bumped whenever a struct layout or a call's meaning changes. */
#define KJ_ABI_VERSION 5
#define KJ_ABI_OLDEST_SERVED 1 /* callers built for ABI 1 .. KJ_ABI_VERSION run unchanged (docs/c-api.md) */

/* ---- Statuses ------------------------------------------------------------------------------ */
typedef int32_t kj_status;
#define KJ_OK 0
#define KJ_ERROR_INVALID_ARGUMENT 1 /* a value is out of its domain: NaN, zero axis, bad type... */
#define KJ_ERROR_NULL_POINTER 2     /* a required pointer is NULL */
#define KJ_ERROR_INVALID_HANDLE 3   /* the mechanism id is null, stale or destroyed */
#define KJ_ERROR_OUT_OF_RANGE 4     /* a body or joint index that this mechanism does not have */
#define KJ_ERROR_NOT_FOUND 5        /* no body or joint by that name */
#define KJ_ERROR_DUPLICATE_NAME 6   /* a body or joint by that name exists already */
#define KJ_ERROR_CAPACITY 7         /* the caller's array or buffer is too small */
#define KJ_ERROR_STRUCT_SIZE 8      /* struct_size does not match, or the struct was not _init'ed */
#define KJ_ERROR_INVALID_STATE 9    /* the call does not apply (e.g. a drive on a spherical joint) */
#define KJ_ERROR_NUMERIC 10         /* the linear algebra backend failed */
#define KJ_ERROR_OUT_OF_MEMORY 11
#define KJ_ERROR_ABI_MISMATCH 12
#define KJ_ERROR_INTERNAL 13
#define KJ_ERROR_PARSE 14 /* a mechanism file is malformed or describes no valid mechanism */
#define KJ_ERROR_VALIDATION                                                                         \
    15 /* kj_mechanism_validate found configuration errors (KJ_SEVERITY_ERROR messages): the report \
          is written and the messages name them (since ABI 4) */

/* ---- Limits (docs/reliability.md): an input past one is refused with a message that names it ---- */
#define KJ_MAX_BODIES 1000000                /* bodies in one mechanism (KJ_ERROR_INVALID_STATE beyond) */
#define KJ_MAX_JOINTS 1000000                /* joints in one mechanism */
#define KJ_MAX_NAME_BYTES 1024               /* a body's or joint's name, UTF-8 bytes without the NUL */
#define KJ_MAX_FILE_BYTES (16 * 1024 * 1024) /* the text of one mechanism file, any format */
#define KJ_MAX_XML_DEPTH 100                 /* element nesting in MJCF, URDF and SDFormat files */
#define KJ_MAX_JSON_DEPTH 64                 /* array and object nesting in JSON files */
#define KJ_MAX_SDFORMAT_LINKS 250            /* <link> elements, and <joint> elements, in an SDFormat file */

/* ---- Basic types --------------------------------------------------------------------------- */
typedef uint64_t kj_mechanism_id; /* slot and generation; 0 is the null id */
#define KJ_NULL_MECHANISM ((kj_mechanism_id)0)
#define KJ_WORLD (-1) /* the body index of the world frame */

typedef struct kj_vec3 {
    double x, y, z;
} kj_vec3;

typedef struct kj_quat {
    double x, y, z, w;
} kj_quat;

typedef struct kj_pose {
    kj_vec3 position; /* mm */
    kj_quat rotation; /* unit quaternion, body frame to world */
} kj_pose;

/* ---- Bodies -------------------------------------------------------------------------------- */
typedef struct kj_body_def {
    uint32_t struct_size;
    uint32_t internal_cookie; /* set by kj_body_def_init */
    const char* name;         /* UTF-8, copied; NULL or "" for none. Unique when given. */
    kj_pose pose;             /* the assembled pose; default identity at the origin */
    int32_t fixed;            /* 1: a static frame the solver never moves (the mechanism's base) */
    int32_t _reserved;
} kj_body_def;

/* ---- Joints -------------------------------------------------------------------------------- */
#define KJ_JOINT_REVOLUTE 0  /* 1 rotational DOF about axis_a */
#define KJ_JOINT_PRISMATIC 1 /* 1 translational DOF along axis_a */
#define KJ_JOINT_SPHERICAL 2 /* 3 rotational DOF about the anchor */
#define KJ_JOINT_UNIVERSAL 3 /* 2 rotational DOF: axis_a on A, axis_b on B, perpendicular */
/* Since ABI 3 (docs/joints.md): */
#define KJ_JOINT_CYLINDRICAL 4    /* turn about and slide along axis_a; the value is the turn (deg) */
#define KJ_JOINT_PLANAR 5         /* B's anchor slides in A's plane normal to axis_a and B turns about it; value: the turn (deg) */
#define KJ_JOINT_SCREW 6          /* turn about axis_a, sliding `lead` mm per turn along it; value: the turn (deg) */
#define KJ_JOINT_POINT_ON_LINE 7  /* B's anchor on A's line along axis_a, B turning freely; value: the slide (mm) */
#define KJ_JOINT_POINT_IN_PLANE 8 /* B's anchor in A's plane normal to axis_a, B turning freely; no value */
#define KJ_JOINT_DISTANCE 9       /* B's anchor at `distance` mm from A's (a rod with a ball at each end); no value */

typedef struct kj_joint_def {
    uint32_t struct_size;
    uint32_t internal_cookie; /* set by kj_joint_def_init */
    const char* name;         /* UTF-8, copied; NULL or "" for none. Unique when given. */
    int32_t type;             /* KJ_JOINT_* */
    int32_t body_a;           /* body index or KJ_WORLD */
    int32_t body_b;           /* body index or KJ_WORLD; not body_a */
    int32_t use_limits;       /* 1: lower_limit .. upper_limit apply (a type with one scalar coordinate) */
    kj_vec3 anchor_a;         /* mm, in A's local frame */
    kj_vec3 anchor_b;         /* mm, in B's local frame */
    kj_vec3 axis_a;           /* in A's local frame; any length but zero (unused by spherical) */
    kj_vec3 axis_b;           /* in B's local frame. Universal: the secondary axis (required).
                                 Revolute/prismatic: zero (default) takes it from the assembled pose. */
    double lower_limit;       /* in the unit of the type's value (kj_joint_type_info.value_unit) */
    double upper_limit;       /* the same unit */
    double value_at_assembly; /* deg or mm: the joint value the assembled pose stands for; default 0 */
    /* Since ABI 3; a def of ABI 1 or 2's size (KJ_JOINT_DEF_SIZE_ABI_2) reads them as 0. */
    double lead;     /* screw: mm of slide per turn, signed (positive: right-handed); not 0 */
    double distance; /* distance: the rod's length, mm; 0 (default) takes it from the assembled pose */
} kj_joint_def;
#define KJ_JOINT_DEF_SIZE_ABI_2 ((uint32_t)offsetof(kj_joint_def, lead)) /* sizeof(kj_joint_def) in ABI 1 and 2: 152 */

/* ---- Couplings (since ABI 3) --------------------------------------------------------------- */
/* An exact equation between two joints' values, value_b = ratio * value_a + offset, held as a
   constraint: gears, racks and pinions, joints that mimic another. Values in the joints' own units
   (deg or mm; kj_joint_get_value), continuous across turns; or, with coordinate_a / coordinate_b,
   any scalar coordinate of a joint (a rack on a cylindrical joint's slide). */
#define KJ_COUPLING_LINEAR 0          /* any two joints with a value; ratio in b's unit per a's */
#define KJ_COUPLING_GEAR 1            /* two turning joints; ratio = turns of b per turn of a, signed */
#define KJ_COUPLING_RACK_AND_PINION 2 /* joint_a turns (the pinion), joint_b slides (the rack); ratio = mm per turn */

typedef struct kj_coupling_def {
    uint32_t struct_size;
    uint32_t internal_cookie; /* set by kj_coupling_def_init */
    const char* name;         /* UTF-8, copied; NULL or "" for none. Unique when given. */
    int32_t type;             /* KJ_COUPLING_*; default linear */
    int32_t joint_a;          /* joint index; its value drives the equation */
    int32_t joint_b;          /* joint index, not joint_a */
    int32_t _reserved;
    double ratio;  /* not 0; default 1 */
    double offset; /* b's unit (deg or mm): value_b when value_a is 0; default 0 */
    /* Which coordinate of each joint (kj_joint_set_coordinate_drive's numbering): -1 (default) the
       joint's value; a cylindrical joint's slide is 1, a planar joint's x and y 0 and 1. */
    int32_t coordinate_a;
    int32_t coordinate_b;
} kj_coupling_def;

/* ---- Solver settings and the solve report -------------------------------------------------- */
typedef struct kj_solver_settings {
    uint32_t struct_size;
    uint32_t internal_cookie;
    int32_t max_iterations;    /* per phase of a sub-step; default 50 */
    int32_t max_substeps;      /* default 1000 */
    double damping;            /* smallest Levenberg-Marquardt damping; default 1e-16 */
    double tolerance_mm;       /* largest constraint error accepted, mm; default 1e-10 */
    double length_scale_mm;    /* converts angular rows to mm; 0 (default) = the mechanism's size */
    double max_drive_step_deg; /* largest revolute drive change per sub-step; default 5 */
    double max_drive_step_mm;  /* largest prismatic drive change per sub-step; 0 (default) = 5 % of the length scale */
    int32_t use_dense_backend; /* 1: the dense backend (as linear_backend = KJ_LINEAR_BACKEND_DENSE); default 0 */
    int32_t linear_backend;    /* KJ_LINEAR_BACKEND_*; default block Cholesky */
} kj_solver_settings;

/* The linear solver behind every Newton step (docs/c-api.md, "Linear backends"). All three give
   the same poses to within the tolerance; they differ in speed. */
#define KJ_LINEAR_BACKEND_BLOCK_CHOLESKY 0 /* sparse, on the bodies' 6x6 blocks: the fastest at every size measured */
#define KJ_LINEAR_BACKEND_CHOLMOD 1        /* SuiteSparse CHOLMOD's sparse LDL', refactored on its captured pattern */
#define KJ_LINEAR_BACKEND_DENSE 2          /* Eigen's dense Cholesky: for cross-checks on small mechanisms */

#define KJ_TERMINATION_CONVERGED 0   /* every joint and drive met within tolerance */
#define KJ_TERMINATION_UNREACHABLE 1 /* drives cannot all be met: closest achievable pose, chain intact */
#define KJ_TERMINATION_SINGULAR 2    /* at a toggle position: the closest pose is held */
#define KJ_TERMINATION_FAILED 3      /* the chain could not be closed: held at the last valid pose */
#define KJ_TERMINATION_NO_SOLVE 4    /* no solve has run yet */
#define KJ_TERMINATION_BUDGET_SPENT                                                                \
    5 /* the chain holds but the drives are not met because the budget ran out while the solve was \
         still closing in (a phase stopped at max_iterations, its residual still falling fast, or  \
         the drive change needed more than max_substeps sub-steps): more of either gets further.   \
         Since ABI 4; an open chain is still FAILED */

typedef struct kj_solve_report {
    uint32_t struct_size;        /* caller: sizeof, or 0; library: the bytes it wrote */
    int32_t converged;           /* 1 when termination is KJ_TERMINATION_CONVERGED */
    int32_t termination;         /* KJ_TERMINATION_* */
    int32_t iterations;          /* Gauss-Newton iterations over all sub-steps and phases */
    int32_t factorizations;      /* numeric factorizations (the rest reused one) */
    int32_t substeps;            /* drive sub-steps taken (large drive changes are split) */
    int32_t active_limit_count;  /* passive joints held at a limit (kj_joint_get_state says which) */
    int32_t clamped_drive_count; /* drive targets clamped into their limits */
    int32_t worst_joint;         /* the joint with the largest error, or -1 */
    int32_t _reserved;
    double residual_mm;            /* largest error of any row, mm (angles scaled by the length scale) */
    double structural_residual_mm; /* largest joint-constraint error, mm */
    double drive_residual_mm;      /* largest drive error, mm (revolute: rad x length scale) */
    double solve_time_ms;
    double singularity_measure; /* ~1 well conditioned, tends to 0 near a toggle position; measured at
                                   this solve's own linearization, never an earlier solve's; -1 where
                                   nothing moves or the rows could not be factorized */
    int32_t reachable;          /* with targets: all met and no active joint at a limit; else = converged */
    int32_t target_count;       /* targets tracked in this solve */
    double target_distance_mm;  /* largest remaining target error, mm */
    /* Since ABI 2 (struct_size 128): the residuals apart by unit, where residual_mm mixes them. */
    double structural_position_mm; /* largest distance a joint's anchors (a slider: its line) miss by, mm */
    double structural_angle_deg;   /* largest joint-constraint error in orientation, deg: a joint's axes off
                                      their alignment, or a held joint's angle past its limit */
    double drive_position_mm;      /* largest prismatic drive error, mm */
    double drive_angle_deg;        /* largest revolute drive error, deg */
    /* Since ABI 4 (struct_size 136): how near the drives come to leaving the passive coordinates
       undetermined (a constraint singularity, docs/motion.md): the smallest singular value of the
       rows' Jacobian in scaled units, estimated with this solve's own factorization of them (never
       below the true value); 0 at a singular pose, -1 where this solve made none (nothing moves, or
       it ended on other rows). kj_mechanism_get_singularity measures it fully. */
    double constraint_singularity;
} kj_solve_report;

/* ---- Assembly ------------------------------------------------------------------------------ */
typedef struct kj_assembly_report {
    uint32_t struct_size;           /* caller: sizeof, or 0; library: the bytes it wrote */
    int32_t closed;                 /* 1: every loop closed within the limits, and the solve that followed converged */
    int32_t group_count;            /* independent groups of moving bodies (each leg of a walker, each finger) */
    int32_t open_group_count;       /* groups no start could close: left exactly where they were */
    int32_t starts;                 /* starting points tried, over all groups */
    int32_t iterations;             /* assembly iterations, over all starts */
    int32_t unsearched_group_count; /* groups above 600 tree coordinates: left to the finishing solve alone */
    int32_t _reserved;
    double residual_mm; /* largest loop error after assembly, before the finishing solve (open groups included) */
} kj_assembly_report;

/* The search's budget for kj_mechanism_assemble_with_settings (since ABI 5);
   kj_assembly_settings_init writes the budget kj_mechanism_assemble uses. */
typedef struct kj_assembly_settings {
    uint32_t struct_size;
    uint32_t internal_cookie;
    int32_t max_starts;     /* starting points tried per group before it is left open; 1 .. 4096, default 256 */
    int32_t max_iterations; /* Levenberg-Marquardt iterations per start; 1 .. 1000, default 200 */
    double work_budget;     /* dense multiply-adds the whole search may spend, shared among the groups;
                               1e3 .. 5e10, default 5e9 (about 0.8 s on a 2020s desktop core) */
} kj_assembly_settings;

/* ---- Joint state --------------------------------------------------------------------------- */
typedef struct kj_joint_state {
    uint32_t struct_size;     /* caller: sizeof, or 0; library: the bytes it wrote */
    int32_t type;             /* KJ_JOINT_* */
    int32_t driven;           /* 1: active joint, its drive target is a boundary condition */
    int32_t drive_clamped;    /* 1: the drive request lay beyond the limits and was clamped */
    int32_t limit_active;     /* 1: a passive joint held at one of its limits */
    int32_t coordinate_count; /* the joint's freedom: 1 revolute/prismatic/screw, 2 universal/cylindrical,
                                 3 spherical/planar, 4 point-on-line, 5 point-in-plane/distance */
    double value;             /* deg or mm: the primary coordinate (see kj_joint_get_value) */
    double drive_request;     /* deg or mm, as set */
    double drive_target;      /* deg or mm, after clamping */
    double coordinates[3];    /* deg or mm: the first three of kj_joint_get_coordinates (which has up to 5) */
} kj_joint_state;

/* One scalar coordinate of a joint (since ABI 3): every drivable joint's value, and the other
   coordinates of a cylindrical joint (0 angle, 1 slide) or a planar one (0 x, 1 y, 2 angle), each
   driven and limited on its own (kj_joint_set_coordinate_drive, kj_joint_set_coordinate_limits). */
typedef struct kj_coordinate_state {
    uint32_t struct_size;  /* caller: sizeof, or 0; library: the bytes it wrote */
    int32_t is_angle;      /* 1: deg, 0: mm */
    int32_t driven;        /* 1: active coordinate, its drive target is a boundary condition */
    int32_t drive_clamped; /* 1: the drive request lay beyond the limits and was clamped */
    int32_t limit_active;  /* 1: a passive coordinate held at one of its limits */
    int32_t use_limits;    /* 1: lower_limit .. upper_limit apply */
    double value;          /* deg or mm, continuous across turns */
    double drive_request;  /* deg or mm, as set */
    double drive_target;   /* deg or mm, after clamping */
    double lower_limit;    /* deg or mm */
    double upper_limit;
} kj_coordinate_state;

/* ---- Validation ---------------------------------------------------------------------------- */
#define KJ_SEVERITY_INFO 0
#define KJ_SEVERITY_WARNING 1
#define KJ_SEVERITY_ERROR 2

#define KJ_MESSAGE_IDLE_SPIN 1 /* a body spins freely about the line through its anchors */
#define KJ_MESSAGE_UNIVERSAL_NOT_PERPENDICULAR 2
#define KJ_MESSAGE_UNCONNECTED_BODY 3 /* no joint reaches the body */
#define KJ_MESSAGE_MULTIPLE_STATIC_BASES 4
#define KJ_MESSAGE_JOINT_TO_ITSELF 5     /* never given: kj_mechanism_add_joint refuses such a joint */
#define KJ_MESSAGE_DEGENERATE_GEOMETRY 6 /* never given: kj_mechanism_add_joint refuses zero or non-finite axes */
#define KJ_MESSAGE_UNDRIVEN_FREEDOM 7
#define KJ_MESSAGE_CONFLICTING_DRIVES 8
#define KJ_MESSAGE_REDUNDANT_CONSTRAINTS 9
#define KJ_MESSAGE_NOT_ASSEMBLED 10  /* the current pose does not satisfy the joints */
#define KJ_MESSAGE_FLOATING_GROUP 11 /* a group of bodies not connected to the world or a fixed body (one message per group) */
#define KJ_MESSAGE_OUTSIDE_LIMITS 12 /* a limited joint's value at the current pose lies outside its limits */
#define KJ_MESSAGE_NEAR_SINGULARITY                                                     \
    13 /* the drives barely determine the mechanism: a constraint singularity's measure \
          below 1e-3 (docs/motion.md); body and joint: the first taking part (since ABI 4) */

#define KJ_MESSAGE_TEXT_CAPACITY 256

typedef struct kj_validation_report {
    uint32_t struct_size; /* caller: sizeof, or 0; library: the bytes it wrote */
    int32_t body_count;
    int32_t moving_body_count;
    int32_t joint_count;
    int32_t drive_count;
    int32_t loop_count;            /* independent loops */
    int32_t grubler_dof;           /* Grubler-Kutzbach estimate: 6 x moving bodies - constraint rows */
    int32_t mobility;              /* true mobility from the rank of the constraint Jacobian */
    int32_t redundant_constraints; /* constraint rows - that rank */
    int32_t undriven_dof;          /* freedom left once the drives are counted */
    int32_t message_count;         /* read them with kj_mechanism_get_message */
    int32_t error_count;
    int32_t warning_count;
    int32_t _reserved;
} kj_validation_report;

typedef struct kj_message {
    uint32_t struct_size; /* caller: sizeof, or 0; library: the bytes it wrote */
    int32_t code;         /* KJ_MESSAGE_* */
    int32_t severity;     /* KJ_SEVERITY_* */
    int32_t body;         /* the body concerned, or -1 */
    int32_t joint;        /* the joint concerned, or -1 */
    int32_t _reserved;
    char text[KJ_MESSAGE_TEXT_CAPACITY]; /* UTF-8, NUL-terminated sentence */
} kj_message;

/* ---- Library ------------------------------------------------------------------------------- */
KJ_API int32_t kj_version_number(void);                    /* KJ_VERSION_NUMBER of the library */
KJ_API const char* kj_version_string(void);                /* "major.minor.patch", static */
KJ_API kj_status kj_check_abi(int32_t header_abi_version); /* pass KJ_ABI_VERSION; KJ_ABI_OLDEST_SERVED .. KJ_ABI_VERSION pass */
KJ_API const char* kj_status_string(kj_status status);     /* static text */
KJ_API const char* kj_last_error_message(void);            /* this thread's last failure; "" if none; valid until the next failing call */

/* ---- Mechanisms ---------------------------------------------------------------------------- */
KJ_API kj_status kj_mechanism_create(kj_mechanism_id* out_mechanism);
KJ_API kj_status kj_mechanism_destroy(kj_mechanism_id mechanism);

KJ_API kj_status kj_body_def_init(kj_body_def* def, uint32_t struct_size);
KJ_API kj_status kj_mechanism_add_body(kj_mechanism_id mechanism, const kj_body_def* def, int32_t* out_body);
KJ_API kj_status kj_mechanism_find_body(kj_mechanism_id mechanism, const char* name, int32_t* out_body);

KJ_API kj_status kj_joint_def_init(kj_joint_def* def, uint32_t struct_size);
KJ_API kj_status kj_mechanism_add_joint(kj_mechanism_id mechanism, const kj_joint_def* def, int32_t* out_joint);
KJ_API kj_status kj_mechanism_find_joint(kj_mechanism_id mechanism, const char* name, int32_t* out_joint);
/* Couplings (since ABI 3): added after their joints; an index is the mechanism's own. */
KJ_API kj_status kj_coupling_def_init(kj_coupling_def* def, uint32_t struct_size);
KJ_API kj_status kj_mechanism_add_coupling(kj_mechanism_id mechanism, const kj_coupling_def* def, int32_t* out_coupling);
KJ_API kj_status kj_mechanism_coupling_count(kj_mechanism_id mechanism, int32_t* out_count);
/* As given; `name` points into the mechanism (valid until it gains a coupling or is destroyed). */
KJ_API kj_status kj_mechanism_get_coupling_def(kj_mechanism_id mechanism, int32_t coupling, kj_coupling_def* out_def);
/* "linear", "gear" or "rack_and_pinion", static text; an unknown type gives KJ_ERROR_INVALID_ARGUMENT. */
KJ_API kj_status kj_coupling_type_name(int32_t type, const char** out_name);

/* Drives: deg or mm. Setting one makes the joint active; clearing makes it passive again. */
KJ_API kj_status kj_joint_set_drive(kj_mechanism_id mechanism, int32_t joint, double value);
KJ_API kj_status kj_joint_clear_drive(kj_mechanism_id mechanism, int32_t joint);
KJ_API kj_status kj_mechanism_set_drive_values(kj_mechanism_id mechanism, const int32_t* joints, const double* values, int32_t count);
KJ_API kj_status kj_joint_set_limits(kj_mechanism_id mechanism, int32_t joint, int32_t use_limits, double lower, double upper);
/* The calls above act on a joint's one scalar coordinate: on a cylindrical or planar joint, which
   has several, they are refused (KJ_ERROR_INVALID_STATE) for these (since ABI 3), which name the
   coordinate (kj_coordinate_state). A coordinate out of range is KJ_ERROR_OUT_OF_RANGE. */
KJ_API kj_status kj_joint_scalar_coordinate_count(kj_mechanism_id mechanism, int32_t joint, int32_t* out_count); /* 0 spherical ... */
KJ_API kj_status kj_joint_set_coordinate_drive(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate, double value);
KJ_API kj_status kj_joint_clear_coordinate_drive(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate);
KJ_API kj_status kj_joint_set_coordinate_limits(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate, int32_t use_limits,
                                                double lower, double upper);
KJ_API kj_status kj_joint_get_coordinate_state(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate,
                                               kj_coordinate_state* out_state);

KJ_API kj_status kj_solver_settings_init(kj_solver_settings* settings, uint32_t struct_size);
KJ_API kj_status kj_mechanism_set_solver_settings(kj_mechanism_id mechanism, const kj_solver_settings* settings);
/* Written as an output struct is (struct_size: the caller's size, or 0), ready to be set again. */
KJ_API kj_status kj_mechanism_get_solver_settings(kj_mechanism_id mechanism, kj_solver_settings* out_settings);

/* Solve: out_report may be NULL. */
KJ_API kj_status kj_mechanism_solve(kj_mechanism_id mechanism, kj_solve_report* out_report);
KJ_API kj_status kj_mechanism_get_solve_report(kj_mechanism_id mechanism, kj_solve_report* out_report);

/* Assembly: closes every loop from a pose that may be far from closed (an imported tree whose loop
   joints are open, a hand-made first guess), on the branch the joint limits allow. Each group of bodies
   coupled by loops is solved in the joint values of a spanning tree: bounded Levenberg-Marquardt from
   the current values, then from a fixed sequence of starts spread over the limits (deterministic).
   Drives are held at their targets: set them first. Groups that close are moved there and a solve
   finishes the pose (its report: kj_mechanism_get_solve_report); groups that cannot close are left
   as they were. Not closing is a result (closed = 0), not an error. out_report may be NULL.
   A one-off call, not for every step: it allocates and may try many starts. */
KJ_API kj_status kj_mechanism_assemble(kj_mechanism_id mechanism, kj_assembly_report* out_report);
/* The same within a budget of the caller's (an editor's button that must answer at once; a fuzzer): a
   search cut short by it leaves the groups it could not close as they were, closed = 0. Settings out
   of range are refused (KJ_ERROR_INVALID_ARGUMENT) before anything changes. */
KJ_API kj_status kj_assembly_settings_init(kj_assembly_settings* settings, uint32_t struct_size);
KJ_API kj_status kj_mechanism_assemble_with_settings(kj_mechanism_id mechanism, const kj_assembly_settings* settings,
                                                     kj_assembly_report* out_report);

/* ---- Reading and writing state ------------------------------------------------------------- */
KJ_API kj_status kj_mechanism_body_count(kj_mechanism_id mechanism, int32_t* out_count);
KJ_API kj_status kj_mechanism_joint_count(kj_mechanism_id mechanism, int32_t* out_count);
KJ_API kj_status kj_body_get_pose(kj_mechanism_id mechanism, int32_t body, kj_pose* out_pose);
/* A moving body: a new warm start. The fixed frame: the whole mechanism is carried with it. */
KJ_API kj_status kj_body_set_pose(kj_mechanism_id mechanism, int32_t body, const kj_pose* pose);
/* Bulk: poses may be NULL to ask only for the count; otherwise capacity >= body count. */
/* Pins a body where it is (1), such as a floating base held for a projection, or frees it (0). */
KJ_API kj_status kj_body_set_fixed(kj_mechanism_id mechanism, int32_t body, int32_t fixed);
KJ_API kj_status kj_mechanism_get_body_poses(kj_mechanism_id mechanism, kj_pose* poses, int32_t capacity, int32_t* out_count);
/* The primary value, in its unit (kj_joint_type_info: value_coordinate, value_unit): revolute, screw,
   cylindrical and planar joints their turn (deg, continuous across turns), prismatic and point-on-line
   joints their slide (mm), universal joints their first angle, spherical joints their total rotation
   since assembly, point-in-plane joints their first in-plane coordinate (mm), distance joints their
   first swing (deg). */
KJ_API kj_status kj_joint_get_value(kj_mechanism_id mechanism, int32_t joint, double* out_value);
/* All free coordinates, 1 to KJ_MAX_JOINT_COORDINATES (a point-in-plane or distance joint has 5), each
   in its unit; kj_joint_type_get_info names them. A universal joint's are its turns about axis A, then
   about axis B; a spherical joint's a rotation vector since assembly (A's frame, deg). */
KJ_API kj_status kj_joint_get_coordinates(kj_mechanism_id mechanism, int32_t joint, double* out_values, int32_t capacity,
                                          int32_t* out_count);
KJ_API kj_status kj_mechanism_get_joint_values(kj_mechanism_id mechanism, double* values, int32_t capacity, int32_t* out_count);
/* The name given at creation, NUL-terminated, into buffer (capacity bytes). *out_needed (may be NULL)
   receives the bytes needed, the NUL included; a smaller capacity returns KJ_ERROR_CAPACITY and writes
   nothing. An unnamed body or joint has the name "". */
KJ_API kj_status kj_body_get_name(kj_mechanism_id mechanism, int32_t body, char* buffer, size_t capacity, size_t* out_needed);
KJ_API kj_status kj_joint_get_name(kj_mechanism_id mechanism, int32_t joint, char* buffer, size_t capacity, size_t* out_needed);
KJ_API kj_status kj_joint_get_state(kj_mechanism_id mechanism, int32_t joint, kj_joint_state* out_state);

/* ---- Validation ---------------------------------------------------------------------------- */
KJ_API kj_status kj_mechanism_validate(kj_mechanism_id mechanism, kj_validation_report* out_report);
/* Messages of the last validation, index 0 .. message_count - 1. A sentence longer than text holds is
   cut at a UTF-8 character and ends in "..."; kj_mechanism_get_message_text gives it whole. */
KJ_API kj_status kj_mechanism_get_message(kj_mechanism_id mechanism, int32_t index, kj_message* out_message);
/* The whole sentence of a message, as kj_joint_get_name gives a name: NUL-terminated into buffer,
 *out_needed the bytes needed (NUL included), KJ_ERROR_CAPACITY and nothing written when it is short. */
KJ_API kj_status kj_mechanism_get_message_text(kj_mechanism_id mechanism, int32_t index, char* buffer, size_t capacity, size_t* out_needed);

/* ---- Inverse mode -------------------------------------------------------------------------- */
/* Active joints are the driven ones; inverse mode finds their values. The list has one entry per
   driven coordinate, the joints' values first (in joint order), then the other coordinates of
   cylindrical and planar joints: a joint driven on two coordinates is listed twice, and
   kj_mechanism_get_active_coordinates (since ABI 3) gives each entry's coordinate. */
KJ_API kj_status kj_mechanism_active_joint_count(kj_mechanism_id mechanism, int32_t* out_count);
KJ_API kj_status kj_mechanism_get_active_joints(kj_mechanism_id mechanism, int32_t* joints, int32_t capacity, int32_t* out_count);
KJ_API kj_status kj_mechanism_get_active_coordinates(kj_mechanism_id mechanism, int32_t* coordinates, int32_t capacity, int32_t* out_count);
/* Pure calculation: the active joints' values (deg or mm, in kj_mechanism_get_active_joints order)
   that bring local_point (mm, link's frame) of link to world_target (mm). The mechanism's poses, drives
   and report are left exactly as they were. out_reachable may be NULL. */
KJ_API kj_status kj_mechanism_solve_inverse(kj_mechanism_id mechanism, int32_t link, kj_vec3 local_point, kj_vec3 world_target,
                                            double* out_values, int32_t capacity, int32_t* out_reachable);
/* The same solve, then its values written into the drives and the mechanism moved there. */
KJ_API kj_status kj_mechanism_drive_to_position(kj_mechanism_id mechanism, int32_t link, kj_vec3 local_point, kj_vec3 world_target,
                                                int32_t* out_reachable);
/* Tracking: while a target is set on a link, every kj_mechanism_solve first moves the drives so the
   link follows it; the solve report carries reachable and target_distance_mm. One target per link;
   setting it again replaces it. Several links may have targets (least squares where they conflict). */
KJ_API kj_status kj_mechanism_set_target(kj_mechanism_id mechanism, int32_t link, kj_vec3 local_point, kj_vec3 world_target);
/* Position and orientation: local_point to world_pose.position and the link's frame to world_pose.rotation,
   for mechanisms with orientational freedom (a hexapod, not a Delta). */
KJ_API kj_status kj_mechanism_set_target_pose(kj_mechanism_id mechanism, int32_t link, kj_vec3 local_point, const kj_pose* world_pose);
KJ_API kj_status kj_mechanism_clear_target(kj_mechanism_id mechanism, int32_t link); /* no target there: nothing to do */

/* ---- Files: the JSON format of docs/file-format.md ------------------------------------------ */
/* Reads a mechanism from JSON text (length bytes; need not be NUL-terminated) into a new mechanism.
   On failure nothing is created, *out_mechanism is left alone, and a sentence with the position
   (line:column, or the JSON pointer of the offending value) goes to error_buffer (capacity bytes,
   always NUL-terminated, truncated if needed; it may be NULL) and to kj_last_error_message. */
KJ_API kj_status kj_mechanism_load_json(const char* text, size_t length, kj_mechanism_id* out_mechanism, char* error_buffer,
                                        size_t capacity);
/* Imports an MJCF (MuJoCo XML) model: its body tree (hinge, slide, ball and free joints; pos, quat,
   euler, axisangle, xyaxes, zaxis; <compiler angle eulerseq autolimits>; default classes; joint ref
   and range) with each <equality><connect> closing a loop as a spherical joint. Bodies without joints
   are welded: to the world as fixed bodies, else merged into their parent. Metres become mm. What is
   not supported yet (joint couplings, welds, ball cones) is listed in message_buffer on success, one
   line each; on failure it holds the error with its line. Meshes, geoms, actuators are ignored.
   keyframe: NULL for the model's initial configuration (qpos0), or the name of a <keyframe><key>: the
   joints are defined at qpos0 and the bodies then placed at the key's qpos, so loops the key leaves
   open (MuJoCo's soft constraints) are closed by the next solve. */
KJ_API kj_status kj_mechanism_import_mjcf(const char* text, size_t length, const char* keyframe, kj_mechanism_id* out_mechanism,
                                          char* message_buffer, size_t capacity);
/* Imports a URDF model with Drake's <loop_joint> extension (read explicitly: standard parsers drop it).
   Links are bodies; revolute, continuous and prismatic joints are joints (limits in deg and mm);
   fixed joints weld links into one body; a root link other than "world" is the fixed base; floating
   joints leave their child free. Each loop joint closes its loop as a revolute. The tree is
   assembled with every limited joint at the middle of its range (its value_at_assembly), since the
   loops are open at the zero configuration anyway; kj_mechanism_assemble closes them on the branch
   the limits allow (set the drives first). Buffers as for MJCF. */
KJ_API kj_status kj_mechanism_import_urdf(const char* text, size_t length, kj_mechanism_id* out_mechanism, char* message_buffer,
                                          size_t capacity);
/* Imports the first model of an SDFormat file, its frames resolved by libsdformat. Each link is a body
   (fixed joints weld links into one) and each joint a joint: revolute, continuous, prismatic, ball,
   universal; a joint to "world" is a joint to the world. Loops are joints too (a link may have two
   parent joints), closed at the declared poses. Buffers as for MJCF. The work is done by the plugin
   libkinematic_joints_sdformat.so next to this library, loaded on first use; KJ_ERROR_INVALID_STATE
   if it is missing (a build without libsdformat). */
KJ_API kj_status kj_mechanism_import_sdformat(const char* text, size_t length, kj_mechanism_id* out_mechanism, char* message_buffer,
                                              size_t capacity);
/* Writes the mechanism as NUL-terminated JSON text. *out_needed (required) receives the bytes needed,
   the NUL included; with a smaller capacity (buffer may then be NULL) the call returns
   KJ_ERROR_CAPACITY and writes nothing. Loading the text gives a mechanism that solves bit-identically
   to this one built afresh: the assembled poses, joints, limits, drives and settings as given. */
KJ_API kj_status kj_mechanism_save_json(kj_mechanism_id mechanism, char* buffer, size_t capacity, size_t* out_needed);

/* ---- State snapshots (docs/snapshots.md, since ABI 4): an editor's undo, a simulation's rewind -------------- */
/* Writes the mechanism's whole variable state into buffer: the poses, the joint values with their
   turns, the drives and their flags, the held limits, the targets, the last solve's report, the motion
   history the next solve predicts from, the velocities and accelerations. *out_needed (required)
   receives its bytes (they change only with the number of targets); with a smaller capacity (buffer
   may then be NULL) the call returns KJ_ERROR_CAPACITY and writes nothing. */
KJ_API kj_status kj_mechanism_save_state(kj_mechanism_id mechanism, void* buffer, size_t capacity, size_t* out_needed);
/* Puts a saved state back: every later solve is bit-identical to a mechanism's that never left it,
   whatever ran in between. Refused with KJ_ERROR_INVALID_ARGUMENT, a message and the mechanism as it
   was: a snapshot of a mechanism with other bodies, joints, couplings or geometry (a twin built the
   same way is the same mechanism), of another format, cut short or damaged, or holding a limit the
   joint no longer has. Limits and settings are the model's, not the state's: a restore keeps the
   ones set now. */
KJ_API kj_status kj_mechanism_restore_state(kj_mechanism_id mechanism, const void* buffer, size_t size);

/* ---- Batch --------------------------------------------------------------------------------- */
/* Solves every mechanism once, across a persistent worker pool: threads = 0 uses the hardware's
   concurrency, 1 solves in the calling thread. Results are bit-identical to kj_mechanism_solve on each
   mechanism alone, for any thread count and order. out (count reports) may be NULL; its first report's
   struct_size is the array's stride: set out[0].struct_size = sizeof *out (0 or an unset value writes
   0.1.0's 96-byte reports, packed). Each id at most once. Engines with their own job system may instead call kj_mechanism_solve on distinct
   mechanisms from their own threads. On failure the first failing mechanism's status and message are returned; the others were still
   solved. */
#define KJ_MAX_BATCH_THREADS 64 /* a larger threads argument uses this many */
KJ_API kj_status kj_solve_batch(const kj_mechanism_id* mechanisms, int32_t count, int32_t threads, kj_solve_report* out);
/* Joins the pool's threads (an engine plugin about to be unloaded); the next batch starts them again.
   On Windows call it before FreeLibrary once kj_solve_batch has used threads: a DLL cannot join threads
   while it is unloaded, so there the pool's threads are left to the process's exit. */
KJ_API kj_status kj_shutdown(void);

/* ---- Joint types --------------------------------------------------------------------------- */
/* The name of a KJ_JOINT_* type as the file formats spell it ("revolute"), static text; an unknown
   type gives KJ_ERROR_INVALID_ARGUMENT and leaves *out_name alone. */
KJ_API kj_status kj_joint_type_name(int32_t type, const char** out_name);
/* A joint type's coordinate's name, static text, in kj_joint_get_coordinates order: "angle", "slide",
   "x", "y", "rotation_x", ... (since ABI 3). A coordinate the type does not have: KJ_ERROR_OUT_OF_RANGE. */
KJ_API kj_status kj_joint_coordinate_name(int32_t type, int32_t coordinate, const char** out_name);

/* Everything about a joint type that a file format, an editor or a binding needs to read and write
   joints of it, filled from the library's own joint table (since ABI 3), so that nobody keeps a
   copy. Every type reads both anchors. */
#define KJ_MAX_JOINT_COORDINATES 5 /* the most coordinates any type has (kj_joint_get_coordinates) */
#define KJ_UNIT_DEG 0              /* an angle: degrees in and out of the ABI */
#define KJ_UNIT_MM 1               /* a length: millimetres */
#define KJ_AXIS_UNUSED 0
#define KJ_AXIS_OPTIONAL 1 /* axis_b: zero takes it from the assembled pose */
#define KJ_AXIS_REQUIRED 2
typedef struct kj_joint_type_info {
    uint32_t struct_size;            /* caller: sizeof, or 0; library: the bytes it wrote */
    int32_t type;                    /* KJ_JOINT_* */
    const char* name;                /* as the file formats spell it (kj_joint_type_name); static text */
    int32_t structural_rows;         /* equations that hold the joint together (its Grubler count) */
    int32_t coordinate_count;        /* free coordinates (kj_joint_get_coordinates) */
    int32_t scalar_coordinate_count; /* leading coordinates that take drives and limits; 0: none */
    int32_t value_coordinate;        /* the primary value's coordinate (kj_joint_get_value) */
    int32_t value_unit;              /* KJ_UNIT_* of the value, and of the drive and limits of a one-coordinate call */
    int32_t value_wraps;             /* 1: the value is an angle kept continuous across turns */
    int32_t axis_a_use;              /* KJ_AXIS_*: KJ_AXIS_REQUIRED or KJ_AXIS_UNUSED */
    int32_t axis_b_use;              /* KJ_AXIS_* */
    int32_t axes_perpendicular;      /* 1: the joint holds axis_a perpendicular to axis_b (universal) */
    int32_t _reserved;
    const char* coordinate_names[KJ_MAX_JOINT_COORDINATES]; /* static text; NULL past coordinate_count */
    int32_t coordinate_units[KJ_MAX_JOINT_COORDINATES];     /* KJ_UNIT_*; -1 past coordinate_count */
    int32_t _reserved2;
} kj_joint_type_info;
/* An unknown type: KJ_ERROR_INVALID_ARGUMENT, *out_info untouched. */
KJ_API kj_status kj_joint_type_get_info(int32_t type, kj_joint_type_info* out_info);

/* ---- Definitions, read back ---------------------------------------------------------------- */
/* A body's or a joint's definition as the caller gave it (limits and `fixed` as last set), written
   into a def prepared by its _init function, so that it can be added to another mechanism as is.
   `name` points into the mechanism: valid until the mechanism gains a body or joint, or is destroyed. */
KJ_API kj_status kj_mechanism_get_body_def(kj_mechanism_id mechanism, int32_t body, kj_body_def* out_def);
KJ_API kj_status kj_mechanism_get_joint_def(kj_mechanism_id mechanism, int32_t joint, kj_joint_def* out_def);

/* ---- Rotations ----------------------------------------------------------------------------- */
/* The rotation by angle_deg about axis (any length but zero) as a unit quaternion, computed with the
   library's own sine and cosine, so that it is the same bits on every platform (since ABI 3). */
KJ_API kj_status kj_rotation_about_axis(kj_vec3 axis, double angle_deg, kj_quat* out_rotation);

/* ---- Velocities (since ABI 3) -------------------------------------------------------------- */
/* The velocities of the pose the last solve left, for the active coordinates' rates (docs/motion.md).
   drive_rates: one per active coordinate, in the order of kj_mechanism_get_active_joints, in deg/s or
   mm/s as its drive; rate_count must be their number. Every body's twist and every drivable
   coordinate's rate follow: joints and couplings hold, a passive joint held at a limit stays still.
   Kept with the state until it changes; the read-outs below refuse velocities of an earlier state
   (KJ_ERROR_INVALID_STATE). Refused before any solve and where the chain is open at the pose. */
typedef struct kj_twist {
    kj_vec3 linear;  /* the velocity of the body's origin, mm/s, world frame */
    kj_vec3 angular; /* its angular velocity, deg/s, world frame */
} kj_twist;

typedef struct kj_velocity_report {
    uint32_t struct_size;  /* caller: sizeof, or 0; library: the bytes it wrote */
    int32_t met;           /* 1: every rate is met, with every joint, coupling and held limit */
    int32_t limited_count; /* active coordinates held at a limit (a drive clamped to it, a joint held at
                              it in inverse mode) that the rates ask to move past it */
    int32_t refinements;   /* refinement steps against this pose's rows */
    int32_t factorized;    /* 1: this call made the factorization it used (none of these rows was at hand) */
    int32_t _reserved;
    double residual; /* the largest miss of a constraint or drive row's rate, mm/s (angular rows:
                        rad/s times the length scale) */
} kj_velocity_report;

KJ_API kj_status kj_mechanism_solve_velocities(kj_mechanism_id mechanism, const double* drive_rates, int32_t rate_count,
                                               kj_velocity_report* out_report);
KJ_API kj_status kj_body_get_velocity(kj_mechanism_id mechanism, int32_t body, kj_twist* out_twist);
/* Bulk: twists may be NULL to ask only for the count; otherwise capacity >= body count. */
KJ_API kj_status kj_mechanism_get_body_velocities(kj_mechanism_id mechanism, kj_twist* twists, int32_t capacity, int32_t* out_count);
/* The velocity of local_point (mm, in the body's frame) of a body, mm/s, world frame. */
KJ_API kj_status kj_body_get_point_velocity(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, kj_vec3* out_velocity);
/* A drivable joint's value rate (deg/s or mm/s, the unit of its value); a joint with several scalar
   coordinates (cylindrical, planar) takes kj_joint_get_coordinate_rate. Types without a value:
   KJ_ERROR_INVALID_STATE. */
KJ_API kj_status kj_joint_get_rate(kj_mechanism_id mechanism, int32_t joint, double* out_rate);
KJ_API kj_status kj_joint_get_coordinate_rate(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate, double* out_rate);

/* ---- Accelerations (since ABI 3) ----------------------------------------------------------- */
/* The accelerations of the solved pose at the velocities kj_mechanism_solve_velocities left, for the
   active coordinates' accelerations (docs/motion.md): drive_accelerations one per active coordinate,
   in active-joint order, in deg/s^2 or mm/s^2 as its drive; acceleration_count must be their number.
   Every body's acceleration and every drivable coordinate's follow, with each joint's and coupling's
   velocity terms (the centripetal and Coriolis parts): joints and couplings hold, a joint held at a
   limit does not accelerate. The report is a kj_velocity_report whose residual is in mm/s^2.
   Refused (KJ_ERROR_INVALID_STATE) without velocities of the state as it is; a velocity solve or any
   change of the state makes the accelerations stale, and the read-outs below refuse them. */
KJ_API kj_status kj_mechanism_solve_accelerations(kj_mechanism_id mechanism, const double* drive_accelerations, int32_t acceleration_count,
                                                  kj_velocity_report* out_report);
/* linear: the acceleration of the body's origin, mm/s^2; angular: its angular acceleration, deg/s^2;
   world frame, in a kj_twist's two fields. */
KJ_API kj_status kj_body_get_acceleration(kj_mechanism_id mechanism, int32_t body, kj_twist* out_acceleration);
/* Bulk: accelerations may be NULL to ask only for the count; otherwise capacity >= body count. */
KJ_API kj_status kj_mechanism_get_body_accelerations(kj_mechanism_id mechanism, kj_twist* accelerations, int32_t capacity,
                                                     int32_t* out_count);
/* The acceleration of local_point (mm, in the body's frame) of a body, mm/s^2, world frame (with its
   centripetal part). */
KJ_API kj_status kj_body_get_point_acceleration(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, kj_vec3* out_acceleration);
/* A drivable joint's value acceleration (deg/s^2 or mm/s^2), or a scalar coordinate's, as the rates. */
KJ_API kj_status kj_joint_get_acceleration(kj_mechanism_id mechanism, int32_t joint, double* out_acceleration);
KJ_API kj_status kj_joint_get_coordinate_acceleration(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate,
                                                      double* out_acceleration);

/* ---- The drive Jacobian (since ABI 3) ------------------------------------------------------- */
/* Per active coordinate (a column, in the order of kj_mechanism_get_active_joints): a body's velocity
   at the solved pose for a unit rate of that coordinate alone (1 deg/s or 1 mm/s), written row-major
   (element [row][column] at row * columns + column). kj_mechanism_get_body_jacobian: 6 rows, the
   origin's velocity (mm/s) then the angular velocity (deg/s), world frame; kj_mechanism_get_point_jacobian:
   3 rows, the velocity of local_point (mm, the body's frame). capacity counts doubles; jacobian NULL
   asks only for the columns. Velocities read back by kj_body_get_velocity stay as they were. */
KJ_API kj_status kj_mechanism_get_body_jacobian(kj_mechanism_id mechanism, int32_t body, double* jacobian, int32_t capacity,
                                                int32_t* out_columns);
KJ_API kj_status kj_mechanism_get_point_jacobian(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, double* jacobian,
                                                 int32_t capacity, int32_t* out_columns);
/* The active coordinates' rates (deg/s or mm/s, active-joint order) that give local_point of a body the
   world velocity (mm/s): least squares where no rates give it (*out_reachable 0), the least norm in
   the rates as given where several do. out_reachable may be NULL. */
KJ_API kj_status kj_mechanism_drive_rates_for_point_velocity(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, kj_vec3 velocity,
                                                             double* out_rates, int32_t capacity, int32_t* out_reachable);

/* ---- Singularities (since ABI 4) ----------------------------------------------------------- */
/* How near the solved pose is to the two singularities of parallel-robot practice (docs/motion.md),
   each as a singular value in scaled units (every length over the mechanism's length scale), so the
   same for a mechanism scaled up or down, and 0 at the singular pose:
   - constraint_measure: the drives no longer determine the passive coordinates (a Delta's platform
     gains a freedom; a slider-crank driven at its slider at a dead centre): the smallest singular
     value of the rows' Jacobian, drives included, the idle spins left out, found with a
     factorization of this very pose (kj_solve_report's constraint_singularity estimates it per solve);
   - inverse_measure: the drives lose control of local_point of body (with with_orientation, of the
     body's pose): the k-th singular value, k = min(3 or 6, active coordinates), of its drive
     Jacobian (a four-bar's rocker at its extreme, a Delta's arm in line with its rods); -1 without
     active coordinates.
   Each lists what takes part in its direction, largest first, those moving at least a tenth of the
   largest, the first KJ_SINGULARITY_LISTED of them (the counts say how many there are): the joints
   and bodies moving along the constraint singularity's direction, and the active coordinates (their
   index in kj_mechanism_get_active_joints order) whose rates the point no longer sees.
   Refused before any solve and where the chain is open at the pose. */
#define KJ_SINGULARITY_LISTED 8
typedef struct kj_singularity_report {
    uint32_t struct_size; /* caller: sizeof, or 0; library: the bytes it wrote */
    int32_t factorized;   /* 1: this call made the factorization it measured */
    double constraint_measure;
    double inverse_measure;
    int32_t constraint_joint_count;
    int32_t constraint_body_count;
    int32_t inverse_drive_count;
    int32_t _reserved;
    int32_t constraint_joints[KJ_SINGULARITY_LISTED];
    int32_t constraint_bodies[KJ_SINGULARITY_LISTED];
    int32_t inverse_drives[KJ_SINGULARITY_LISTED];
} kj_singularity_report;

KJ_API kj_status kj_mechanism_get_singularity(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, int32_t with_orientation,
                                              kj_singularity_report* out_report);

/* ---- Joint read-back for editors (docs/editor.md, since ABI 4) --------------------------------- */
#define KJ_READOUT_SCALARS 3    /* scalar coordinates a readout holds: planar has three */
#define KJ_COORDINATE_LIMITED 1 /* its limits apply */
#define KJ_COORDINATE_DRIVEN 2  /* an active coordinate */
#define KJ_COORDINATE_CLAMPED 4 /* its drive request lay beyond a limit and was clamped */
#define KJ_COORDINATE_HELD 8    /* a passive coordinate held at one of its limits */

/* One joint at the current pose, world frame. */
typedef struct kj_joint_readout {
    uint32_t struct_size;                         /* the first element's: the array's stride (below) */
    int32_t type;                                 /* KJ_JOINT_* */
    int32_t coordinate_count;                     /* its free coordinates (kj_joint_get_coordinates) */
    int32_t scalar_count;                         /* its scalar coordinates (drives and limits act on them): 0 .. 3 */
    int32_t scalar_flags[KJ_READOUT_SCALARS];     /* KJ_COORDINATE_* bits, per scalar coordinate */
    int32_t open;                                 /* 1: a row misses by more than the solver's tolerance (debug draw's KJ_STYLE_OPEN) */
    kj_vec3 anchor_a;                             /* mm: the anchor on A, in the world */
    kj_vec3 anchor_b;                             /* mm: the anchor on B */
    kj_vec3 axis_a;                               /* unit: A's axis (the one the joint froze) in the world */
    kj_vec3 axis_b;                               /* unit: B's axis (a universal joint's secondary axis) */
    double residual_mm;                           /* how far its position rows miss, mm (0 where it holds) */
    double residual_deg;                          /* how far its orientation rows miss, as an angle */
    double axes_angle_deg;                        /* between axis_a and axis_b: 90 for a universal joint that holds */
    double coordinates[KJ_MAX_JOINT_COORDINATES]; /* deg or mm, as kj_joint_get_coordinates */
    double scalar_value[KJ_READOUT_SCALARS];      /* deg or mm, continuous across turns (kj_coordinate_state.value) */
    double lower_limit[KJ_READOUT_SCALARS];       /* deg or mm, as set */
    double upper_limit[KJ_READOUT_SCALARS];
    double to_lower[KJ_READOUT_SCALARS]; /* value - lower limit (negative: beyond it); +infinity without limits */
    double to_upper[KJ_READOUT_SCALARS]; /* upper limit - value */
} kj_joint_readout;

/* Every joint's readout, in joint order, for one frame of a whole scene. readouts may be NULL to ask
   only for the count; otherwise capacity >= joint count, and the first readout's struct_size is the
   array's stride: set readouts[0].struct_size = sizeof *readouts (a later library then writes only
   that many bytes of each). out_count may be NULL when readouts is not. */
KJ_API kj_status kj_mechanism_get_joint_readouts(kj_mechanism_id mechanism, kj_joint_readout* readouts, int32_t capacity,
                                                 int32_t* out_count);

/* ---- Debug draw (docs/editor.md, since ABI 4) ------------------------------------------------ */
/* What a segment, point or label depicts (kind). */
#define KJ_DRAW_AXIS 1        /* a joint's axis or axes */
#define KJ_DRAW_SYMBOL 2      /* its symbol: a revolute's disc (on A) and needle (on B), a spherical's rings, a slide's end marks */
#define KJ_DRAW_LIMIT 3       /* its limits: a revolute's arc, a slide's stretch between its limits */
#define KJ_DRAW_CONNECTOR 4   /* a body's origin to its anchor */
#define KJ_DRAW_GAP 5         /* anchor A to anchor B of a joint that is open */
#define KJ_DRAW_TARGET 6      /* a target's crosshair and point */
#define KJ_DRAW_TARGET_LINE 7 /* the link's point to its target */
#define KJ_DRAW_ANCHOR 8      /* a joint's anchor (points) */
#define KJ_DRAW_VALUE 9       /* a joint's value (labels) */
/* How it stands (style bits). */
#define KJ_STYLE_BODY_A 1       /* on body A's side */
#define KJ_STYLE_BODY_B 2       /* on body B's side */
#define KJ_STYLE_NEAR_LIMIT 4   /* a coordinate within KJ_DRAW_NEAR_SHARE of its range from a limit, or beyond */
#define KJ_STYLE_OPEN 8         /* the joint misses by more than the solver's tolerance */
#define KJ_STYLE_UNREACHABLE 16 /* a target its link does not meet */
#define KJ_STYLE_DRIVEN 32      /* the joint has an active coordinate */
#define KJ_DRAW_NEAR_SHARE 0.05
/* What to leave out (flags). */
#define KJ_DRAW_NO_CONNECTORS 1
#define KJ_DRAW_NO_LABELS 2
#define KJ_DRAW_LABEL_BYTES 32

typedef struct kj_draw_segment {
    kj_vec3 from; /* mm, world */
    kj_vec3 to;
    int32_t kind;  /* KJ_DRAW_* */
    int32_t style; /* KJ_STYLE_* bits */
    int32_t joint; /* the joint it depicts, or -1 (a target's) */
    int32_t body;  /* the body whose side it is on (or the target's link), or -1 */
} kj_draw_segment;

typedef struct kj_draw_point {
    kj_vec3 at;
    int32_t kind, style, joint, body;
} kj_draw_point;

typedef struct kj_draw_label {
    kj_vec3 at;
    int32_t kind, style, joint, body;
    char text[KJ_DRAW_LABEL_BYTES]; /* NUL-terminated ASCII: "12.50 deg", "3.20 mm" */
} kj_draw_label;

/* Everything to draw of the mechanism at its current pose, in world coordinates: per joint its axis,
   symbol, limits, anchors, its connectors to its bodies' origins and its value; a gap where it is
   open; per target its crosshair and its line to the link. symbol_mm: a symbol's size (0: a tenth of
   the mechanism's length scale). Each *out_*_count (required) receives how many there are; a buffer
   may be NULL to leave that kind out; a buffer given with a smaller capacity is KJ_ERROR_CAPACITY and
   nothing is written. */
KJ_API kj_status kj_mechanism_debug_draw(kj_mechanism_id mechanism, int32_t flags, double symbol_mm, kj_draw_segment* segments,
                                         int32_t segment_capacity, int32_t* out_segment_count, kj_draw_point* points,
                                         int32_t point_capacity, int32_t* out_point_count, kj_draw_label* labels, int32_t label_capacity,
                                         int32_t* out_label_count);

/* ---- Names --------------------------------------------------------------------------------- */
/* "converged", "unreachable", "singular", "failed", "no solve", "budget spent" for a KJ_TERMINATION_*; static text,
   "unknown termination" for other values. */
KJ_API const char* kj_termination_string(int32_t termination);

#ifdef __cplusplus
}
#endif

#endif /* KINEMATIC_JOINTS_KJ_H */
