/* What the C library gives, for the Godot tests to compare the addon with:
 *   delta19 DELTA19_JSON OUT_FILE FRAMES: delta19 loaded from its JSON file along the reference
 *     forward trajectory; per frame the drive values (active-joint order), the converged flag and
 *     every body's pose as a rotation matrix and an origin in metres, as little-endian doubles
 *     (test_delta19.gd);
 *   import FORMAT IN_FILE OUT_JSON: an MJCF or URDF file imported and saved as JSON (test_formats.gd).
 * Usage: kj_godot_reference delta19 ... | import ... */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kinematic_joints/kj.h"
#include "reference_mechanisms.h"

static int fail(const char* what) {
    fprintf(stderr, "kj_godot_reference: %s: %s\n", what, kj_last_error_message());
    return 1;
}

static char* read_file(const char* path, size_t* out_length) {
    FILE* file = fopen(path, "rb");
    if (!file) return NULL;
    fseek(file, 0, SEEK_END);
    const long length = ftell(file);
    fseek(file, 0, SEEK_SET);
    char* text = (char*)malloc((size_t)length + 1);
    if (text && fread(text, 1, (size_t)length, file) != (size_t)length) {
        free(text);
        text = NULL;
    }
    fclose(file);
    *out_length = (size_t)length;
    return text;
}

static void write_doubles(FILE* out, const double* values, int count) { fwrite(values, sizeof(double), (size_t)count, out); }

static int import_file(const char* format, const char* in_path, const char* out_path) {
    size_t length = 0;
    char* text = read_file(in_path, &length);
    if (!text) return fail(in_path);
    kj_mechanism_id mechanism = KJ_NULL_MECHANISM;
    char message[2048];
    const kj_status status = strcmp(format, "mjcf") == 0 ? kj_mechanism_import_mjcf(text, length, NULL, &mechanism, message, sizeof message)
                             : strcmp(format, "urdf") == 0 ? kj_mechanism_import_urdf(text, length, &mechanism, message, sizeof message)
                                                           : KJ_ERROR_INVALID_ARGUMENT;
    free(text);
    if (status != KJ_OK) return fail(in_path);
    size_t needed = 0;
    kj_mechanism_save_json(mechanism, NULL, 0, &needed);
    char* json = (char*)malloc(needed);
    if (!json || kj_mechanism_save_json(mechanism, json, needed, &needed) != KJ_OK) return fail("save_json");
    FILE* out = fopen(out_path, "wb");
    if (!out) return fail(out_path);
    fputs(json, out);
    fclose(out);
    free(json);
    kj_mechanism_destroy(mechanism);
    return 0;
}

static int delta19_trajectory(int argc, char** argv);

int main(int argc, char** argv) {
    if (argc == 5 && strcmp(argv[1], "delta19") == 0) return delta19_trajectory(argc - 1, argv + 1);
    if (argc == 5 && strcmp(argv[1], "import") == 0) return import_file(argv[2], argv[3], argv[4]);
    fprintf(stderr, "usage: kj_godot_reference delta19 DELTA19_JSON OUT_FILE FRAMES | import FORMAT IN_FILE OUT_JSON\n");
    return 2;
}

static int delta19_trajectory(int argc, char** argv) {
    (void)argc;
    const int frames = atoi(argv[3]);
    size_t length = 0;
    char* text = read_file(argv[1], &length);
    if (!text) return fail(argv[1]);
    kj_mechanism_id mechanism = KJ_NULL_MECHANISM;
    char message[512];
    if (kj_mechanism_load_json(text, length, &mechanism, message, sizeof message) != KJ_OK) return fail(message);
    free(text);
    int32_t active[8], active_count = 0, body_count = 0;
    if (kj_mechanism_get_active_joints(mechanism, active, 8, &active_count) != KJ_OK) return fail("active joints");
    if (kj_mechanism_body_count(mechanism, &body_count) != KJ_OK) return fail("body count");
    FILE* out = fopen(argv[2], "wb");
    if (!out) return fail(argv[2]);
    const double header[3] = {frames, active_count, body_count};
    write_doubles(out, header, 3);
    for (int k = 0; k < frames; ++k) {
        double motors[3], tcp, drives[8];
        kjref_delta19_forward_step(k, 0.0, motors, &tcp);
        for (int32_t i = 0; i < active_count; ++i) {
            char name[64];
            size_t needed = 0;
            if (kj_joint_get_name(mechanism, active[i], name, sizeof name, &needed) != KJ_OK) return fail("joint name");
            drives[i] = strncmp(name, "motor_", 6) == 0 ? motors[name[6] - '0'] : tcp;
        }
        if (kj_mechanism_set_drive_values(mechanism, active, drives, active_count) != KJ_OK) return fail("drives");
        kj_solve_report report;
        report.struct_size = sizeof report;
        if (kj_mechanism_solve(mechanism, &report) != KJ_OK) return fail("solve");
        const double converged = report.converged;
        write_doubles(out, drives, active_count);
        write_doubles(out, &converged, 1);
        for (int32_t b = 0; b < body_count; ++b) {
            kj_pose p;
            if (kj_body_get_pose(mechanism, b, &p) != KJ_OK) return fail("pose");
            const double x = p.rotation.x, y = p.rotation.y, z = p.rotation.z, w = p.rotation.w;
            const double frame[12] = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),   2 * (x * z + y * w),   2 * (x * y + z * w),
                                      1 - 2 * (x * x + z * z), 2 * (y * z - x * w),   2 * (x * z - y * w),   2 * (y * z + x * w),
                                      1 - 2 * (x * x + y * y), p.position.x / 1000.0, p.position.y / 1000.0, p.position.z / 1000.0};
            write_doubles(out, frame, 12);
        }
    }
    fclose(out);
    kj_mechanism_destroy(mechanism);
    return 0;
}
